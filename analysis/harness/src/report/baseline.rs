//! The regression baseline (`reports/baseline.json`): the reuse figures CI compares against,
//! per task and approach every rule's ratio and every component's reuse frequency, and per
//! task the ordering of approaches under every rule. [`compare`] lists each change that
//! matters: a ratio moving by more than [`RATIO_TOLERANCE`], a frequency changing, an
//! ordering changing, or a task, approach, rule or component present on one side only.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::Context;
use serde::{Deserialize, Serialize};

use super::figures::ReuseFigures;

/// Version of the baseline's format.
pub const BASELINE_VERSION: u32 = 1;

/// How far a ratio may move before it counts as a change.
pub const RATIO_TOLERANCE: f64 = 0.005;

/// The baseline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Baseline {
    /// [`BASELINE_VERSION`].
    pub version: u32,
    /// Per task id.
    pub tasks: BTreeMap<String, BaselineTask>,
}

/// One task's figures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BaselineTask {
    /// Per approach id.
    pub implementations: BTreeMap<String, BaselineImplementation>,
    /// Per rule, the approaches from the highest value down, ties grouped.
    pub orderings: BTreeMap<String, Vec<Vec<String>>>,
}

/// One implementation's figures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BaselineImplementation {
    /// Per rule, its value (`null` without a denominator).
    pub ratios: BTreeMap<String, Option<f64>>,
    /// Per named component, the instances created.
    pub frequencies: BTreeMap<String, u32>,
}

impl Baseline {
    /// The baseline of `figures`.
    pub fn of(figures: &ReuseFigures) -> Baseline {
        let tasks = figures
            .tasks
            .iter()
            .map(|t| {
                let implementations = t
                    .implementations
                    .iter()
                    .map(|i| {
                        (
                            i.approach.clone(),
                            BaselineImplementation {
                                ratios: i.rules.iter().map(|r| (r.rule.clone(), r.value)).collect(),
                                frequencies: i
                                    .components
                                    .iter()
                                    .map(|c| (c.name.clone(), c.frequency))
                                    .collect(),
                            },
                        )
                    })
                    .collect();
                let orderings = t
                    .orderings
                    .iter()
                    .map(|o| (o.rule.clone(), o.order.clone()))
                    .collect();
                (
                    t.id.clone(),
                    BaselineTask {
                        implementations,
                        orderings,
                    },
                )
            })
            .collect();
        Baseline {
            version: BASELINE_VERSION,
            tasks,
        }
    }

    /// Reads a baseline file.
    pub fn load(path: &Path) -> anyhow::Result<Baseline> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read the baseline {}", path.display()))?;
        let baseline: Baseline = serde_json::from_str(&text)
            .with_context(|| format!("{} is not a reuse baseline", path.display()))?;
        anyhow::ensure!(
            baseline.version == BASELINE_VERSION,
            "{} has baseline version {}, this harness reads version {BASELINE_VERSION}",
            path.display(),
            baseline.version
        );
        Ok(baseline)
    }

    /// The baseline as the JSON text written to its file.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("the baseline serializes") + "\n"
    }
}

/// Each key of `a` or `b` with its value on either side.
fn sides<'a, V>(
    a: &'a BTreeMap<String, V>,
    b: &'a BTreeMap<String, V>,
) -> Vec<(&'a str, Option<&'a V>, Option<&'a V>)> {
    let mut keys: Vec<&str> = a.keys().chain(b.keys()).map(String::as_str).collect();
    keys.sort_unstable();
    keys.dedup();
    keys.into_iter().map(|k| (k, a.get(k), b.get(k))).collect()
}

fn ratio_text(v: Option<f64>) -> String {
    v.map_or_else(|| "none".to_string(), |v| format!("{v:.4}"))
}

fn order_text(order: &[Vec<String>]) -> String {
    if order.is_empty() {
        return "no figures".to_string();
    }
    let ranks: Vec<String> = order.iter().map(|tied| tied.join(" = ")).collect();
    ranks.join(" > ")
}

/// Every change from `baseline` to `current` that matters, one line each naming the
/// figure; empty when the figures hold.
pub fn compare(baseline: &Baseline, current: &Baseline) -> Vec<String> {
    let mut out = Vec::new();
    for (task, before, after) in sides(&baseline.tasks, &current.tasks) {
        let (before, after) = match (before, after) {
            (Some(b), Some(a)) => (b, a),
            (Some(_), None) => {
                out.push(format!("task {task}: in the baseline, not measured now"));
                continue;
            }
            (None, _) => {
                out.push(format!("task {task}: measured now, not in the baseline"));
                continue;
            }
        };
        for (approach, b, a) in sides(&before.implementations, &after.implementations) {
            let (b, a) = match (b, a) {
                (Some(b), Some(a)) => (b, a),
                (Some(_), None) => {
                    out.push(format!(
                        "{task} {approach}: in the baseline, not measured now"
                    ));
                    continue;
                }
                (None, _) => {
                    out.push(format!(
                        "{task} {approach}: measured now, not in the baseline"
                    ));
                    continue;
                }
            };
            for (rule, rb, ra) in sides(&b.ratios, &a.ratios) {
                let moved = match (rb, ra) {
                    (Some(Some(x)), Some(Some(y))) => (x - y).abs() > RATIO_TOLERANCE,
                    (Some(x), Some(y)) => x != y,
                    _ => true,
                };
                if moved {
                    let show = |v: Option<&Option<f64>>| {
                        v.map_or_else(|| "absent".to_string(), |v| ratio_text(*v))
                    };
                    out.push(format!(
                        "{task} {approach} ratio {rule}: {} -> {}",
                        show(rb),
                        show(ra)
                    ));
                }
            }
            for (component, fb, fa) in sides(&b.frequencies, &a.frequencies) {
                if fb != fa {
                    let show =
                        |v: Option<&u32>| v.map_or_else(|| "absent".to_string(), u32::to_string);
                    out.push(format!(
                        "{task} {approach} frequency of {component}: {} -> {}",
                        show(fb),
                        show(fa)
                    ));
                }
            }
        }
        for (rule, ob, oa) in sides(&before.orderings, &after.orderings) {
            if ob != oa {
                let show = |v: Option<&Vec<Vec<String>>>| {
                    v.map_or_else(|| "absent".to_string(), |o| order_text(o))
                };
                out.push(format!(
                    "{task} ordering under {rule}: {} -> {}",
                    show(ob),
                    show(oa)
                ));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn baseline(ratio: f64, frequency: u32, order: &[&str]) -> Baseline {
        let implementation = BaselineImplementation {
            ratios: BTreeMap::from([("component".to_string(), Some(ratio))]),
            frequencies: BTreeMap::from([("Sequence".to_string(), frequency)]),
        };
        Baseline {
            version: BASELINE_VERSION,
            tasks: BTreeMap::from([(
                "t1".to_string(),
                BaselineTask {
                    implementations: BTreeMap::from([("classical-bt".to_string(), implementation)]),
                    orderings: BTreeMap::from([(
                        "component".to_string(),
                        order.iter().map(|a| vec![a.to_string()]).collect(),
                    )]),
                },
            )]),
        }
    }

    #[test]
    fn small_moves_pass_and_every_change_is_named() {
        let base = baseline(0.300, 2, &["a", "b"]);
        assert!(compare(&base, &baseline(0.304, 2, &["a", "b"])).is_empty());
        let changes = compare(&base, &baseline(0.306, 3, &["b", "a"]));
        assert_eq!(
            changes,
            [
                "t1 classical-bt ratio component: 0.3000 -> 0.3060",
                "t1 classical-bt frequency of Sequence: 2 -> 3",
                "t1 ordering under component: a > b -> b > a",
            ]
        );
    }

    #[test]
    fn a_task_on_one_side_only_is_a_change() {
        let base = baseline(0.3, 2, &["a"]);
        let mut current = base.clone();
        let t1 = current.tasks.remove("t1").unwrap();
        current.tasks.insert("t2".to_string(), t1);
        assert_eq!(
            compare(&base, &current),
            [
                "task t1: in the baseline, not measured now",
                "task t2: measured now, not in the baseline",
            ]
        );
    }
}
