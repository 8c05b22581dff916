//! The tour planning problem: named waypoints (the robot's start first, then the targets)
//! and the travel cost between every pair.

use nalgebra::{DMatrix, Point2};

use super::error::TourError;

/// A named place in the map.
#[derive(Debug, Clone, PartialEq)]
pub struct Waypoint {
    /// Name, a PDDL identifier.
    pub name: String,
    /// Position in the world frame (metres).
    pub position: Point2<f64>,
}

impl Waypoint {
    /// The waypoint `name` at `position`.
    pub fn new(name: impl Into<String>, position: Point2<f64>) -> Self {
        Self {
            name: name.into(),
            position,
        }
    }
}

/// Visit every target once, starting from waypoint 0, with the least total travel cost.
#[derive(Debug, Clone, PartialEq)]
pub struct TourProblem {
    waypoints: Vec<Waypoint>,
    costs: DMatrix<f64>,
}

/// A visit order and its total cost.
#[derive(Debug, Clone, PartialEq)]
pub struct TourPlan {
    /// Waypoint indices of the targets in visiting order (the start, index 0, is implicit).
    pub order: Vec<usize>,
    /// Total travel cost of the order.
    pub cost: f64,
}

/// Whether `name` is a PDDL identifier: a letter, then letters, digits, `-` or `_`.
fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
}

impl TourProblem {
    /// The problem over `waypoints` (the first is the robot's start) with `costs[(i, j)]` the
    /// cost of travelling from waypoint `i` to `j`; infinite costs mark impossible moves.
    pub fn new(waypoints: Vec<Waypoint>, costs: DMatrix<f64>) -> Result<Self, TourError> {
        let n = waypoints.len();
        if n == 0 {
            return Err(TourError::NoStart);
        }
        if costs.nrows() != n || costs.ncols() != n {
            return Err(TourError::MatrixShape {
                rows: costs.nrows(),
                cols: costs.ncols(),
                waypoints: n,
            });
        }
        for (i, w) in waypoints.iter().enumerate() {
            if !is_identifier(&w.name) {
                return Err(TourError::BadName(w.name.clone()));
            }
            if waypoints[..i]
                .iter()
                .any(|v| v.name.eq_ignore_ascii_case(&w.name))
            {
                return Err(TourError::DuplicateName(w.name.clone()));
            }
        }
        for from in 0..n {
            for to in 0..n {
                let cost = costs[(from, to)];
                if cost.is_nan() || cost < 0.0 {
                    return Err(TourError::BadCost { from, to, cost });
                }
            }
        }
        Ok(Self { waypoints, costs })
    }

    /// The waypoints, the robot's start first.
    pub fn waypoints(&self) -> &[Waypoint] {
        &self.waypoints
    }

    /// Travel cost from waypoint `from` to waypoint `to`.
    pub fn cost(&self, from: usize, to: usize) -> f64 {
        self.costs[(from, to)]
    }

    /// Number of targets (waypoints other than the start).
    pub fn target_count(&self) -> usize {
        self.waypoints.len() - 1
    }

    /// Total cost of visiting the waypoints `order` in turn from the start.
    pub fn tour_cost(&self, order: &[usize]) -> f64 {
        std::iter::once(0)
            .chain(order.iter().copied())
            .zip(order.iter().copied())
            .map(|(a, b)| self.cost(a, b))
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wps(names: &[&str]) -> Vec<Waypoint> {
        names
            .iter()
            .map(|n| Waypoint::new(*n, Point2::origin()))
            .collect()
    }

    #[test]
    fn validates_shape_names_and_costs() {
        let m = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 1.0, 0.0]);
        assert!(TourProblem::new(wps(&["start", "kitchen_1"]), m.clone()).is_ok());
        assert_eq!(
            TourProblem::new(wps(&["start", "1st"]), m.clone()),
            Err(TourError::BadName("1st".into()))
        );
        assert_eq!(
            TourProblem::new(wps(&["a b", "x"]), m.clone()),
            Err(TourError::BadName("a b".into()))
        );
        assert_eq!(
            TourProblem::new(wps(&["start", "START"]), m.clone()),
            Err(TourError::DuplicateName("START".into()))
        );
        assert!(matches!(
            TourProblem::new(wps(&["start"]), m.clone()),
            Err(TourError::MatrixShape {
                rows: 2,
                cols: 2,
                waypoints: 1
            })
        ));
        assert_eq!(TourProblem::new(vec![], m), Err(TourError::NoStart));
        let bad = DMatrix::from_row_slice(2, 2, &[0.0, -1.0, 1.0, 0.0]);
        assert!(matches!(
            TourProblem::new(wps(&["s", "t"]), bad),
            Err(TourError::BadCost { from: 0, to: 1, .. })
        ));
    }

    #[test]
    fn tour_cost_sums_legs_from_start() {
        let m = DMatrix::from_row_slice(3, 3, &[0.0, 2.0, 5.0, 2.0, 0.0, 4.0, 5.0, 4.0, 0.0]);
        let p = TourProblem::new(wps(&["s", "a", "b"]), m).unwrap();
        assert_eq!(p.target_count(), 2);
        assert_eq!(p.tour_cost(&[1, 2]), 6.0);
        assert_eq!(p.tour_cost(&[2, 1]), 9.0);
        assert_eq!(p.tour_cost(&[]), 0.0);
    }
}
