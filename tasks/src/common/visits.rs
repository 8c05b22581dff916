//! Scenario side (environment, measured in no task): the ground-truth record of the visits
//! to named places that tasks 1 and 5 judge a claimed visit order by.

use nalgebra::Point2;

use crate::interface::Claim;

/// For each place, the times the robot's true centre came within the reach distance after
/// having been outside it, and whether it is inside now.
#[derive(Debug, Clone, PartialEq)]
pub struct Visits {
    names: Vec<String>,
    places: Vec<Point2<f64>>,
    reach: f64,
    times: Vec<Vec<f64>>,
    inside: Vec<bool>,
}

impl Visits {
    /// No visits yet to the places `names` at `places`, reached within `reach` metres.
    pub fn new(names: Vec<String>, places: Vec<Point2<f64>>, reach: f64) -> Visits {
        let n = names.len();
        Visits {
            names,
            places,
            reach,
            times: vec![Vec::new(); n],
            inside: vec![false; n],
        }
    }

    /// Records the robot's true position `p` at `time`.
    pub fn observe(&mut self, time: f64, p: &Point2<f64>) {
        for (i, place) in self.places.iter().enumerate() {
            let near = nalgebra::distance(place, p) <= self.reach;
            if near && !self.inside[i] {
                self.times[i].push(time);
            }
            self.inside[i] = near;
        }
    }

    /// The places never visited, in their order.
    fn unvisited(&self) -> Vec<&str> {
        let never = self
            .names
            .iter()
            .zip(&self.times)
            .filter(|(_, t)| t.is_empty());
        never.map(|(name, _)| name.as_str()).collect()
    }

    /// Why the claimed order is not what the robot drove, if it is not: every place must be
    /// claimed once, and each must have been visited after the one claimed before it.
    fn check_order(&self, order: &[String]) -> Option<String> {
        let mut sorted: Vec<&str> = order.iter().map(String::as_str).collect();
        sorted.sort_unstable();
        let mut names: Vec<&str> = self.names.iter().map(String::as_str).collect();
        names.sort_unstable();
        if sorted != names {
            return Some(format!(
                "the claimed order {order:?} is not a tour of all targets"
            ));
        }
        let mut since = 0.0;
        for name in order {
            let i = self.names.iter().position(|n| n == name)?;
            match self.times[i].iter().find(|&&t| t >= since) {
                Some(&t) => since = t,
                None => {
                    return Some(format!(
                        "{name} was not visited where the claimed order has it"
                    ));
                }
            }
        }
        None
    }

    /// Why the goal was not achieved, if it was not: the order the implementation claimed
    /// (`None` when it did not finish) is not what the robot drove, or a place was never
    /// visited.
    pub fn judge(&self, claim: Option<&Claim>) -> Option<String> {
        let unvisited = self.unvisited();
        match claim {
            None => None,
            Some(Claim::VisitOrder(order)) => self.check_order(order),
            Some(other) => Some(format!("claimed {other:?} instead of a visit order")),
        }
        .or_else(|| {
            (!unvisited.is_empty()).then(|| format!("not visited: {}", unvisited.join(", ")))
        })
    }
}
