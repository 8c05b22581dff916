//! The regression baseline (`reports/baseline.json`): the reuse figures CI compares against,
//! per task or variant of a task and approach every rule's ratio, the new code G, G + D and
//! the interface definitions I in lines and in tokens, the glue copied from other tasks,
//! every component's reuse frequency and marginal lines C_k, and per task or variant the
//! ordering of approaches under every rule; per configured change and approach its costs ([`CHANGE_COSTS`]).
//! [`compare`] lists each change that matters: a ratio moving by more than
//! [`RATIO_TOLERANCE`], a count, frequency, C_k or change cost changing at all, an ordering
//! changing, or a task, approach, rule, count, component or change present on one side
//! only. A baseline with an unknown or a duplicate key does not load; one written before
//! change costs were measured loads with none.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::Context;
use serde::{Deserialize, Serialize};

use analysis::reuse::report::{ChangeCost, needed_lines};

use super::figures::ReuseFigures;

/// Version of the baseline's format.
pub const BASELINE_VERSION: u32 = 2;

/// How far a ratio may move before it counts as a change.
pub const RATIO_TOLERANCE: f64 = 0.005;

/// The baseline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Baseline {
    /// [`BASELINE_VERSION`].
    pub version: u32,
    /// Per task id.
    #[serde(deserialize_with = "unique_keys")]
    pub tasks: BTreeMap<String, BaselineTask>,
    /// Per change (`from -> to`).
    #[serde(default, deserialize_with = "unique_keys")]
    pub changes: BTreeMap<String, BaselineChange>,
}

/// One change's costs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaselineChange {
    /// Per approach id, the costs by name ([`CHANGE_COSTS`]).
    #[serde(deserialize_with = "unique_keys")]
    pub implementations: BTreeMap<String, BaselineCost>,
}

/// One approach's costs of a change.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaselineCost {
    /// The costs compared exactly, by name ([`CHANGE_COSTS`]).
    #[serde(deserialize_with = "unique_keys")]
    pub counts: BTreeMap<String, usize>,
}

/// One task's figures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaselineTask {
    /// Per approach id.
    #[serde(deserialize_with = "unique_keys")]
    pub implementations: BTreeMap<String, BaselineImplementation>,
    /// Per rule, the approaches from the highest value down, ties grouped.
    #[serde(deserialize_with = "unique_keys")]
    pub orderings: BTreeMap<String, Vec<Vec<String>>>,
}

/// One implementation's figures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaselineImplementation {
    /// Per rule, its value (`null` without a denominator).
    #[serde(deserialize_with = "unique_keys")]
    pub ratios: BTreeMap<String, Option<f64>>,
    /// The counts compared exactly, by name ([`COUNTS`]).
    #[serde(deserialize_with = "unique_keys")]
    pub counts: BTreeMap<String, usize>,
    /// Per named component, the instances created.
    #[serde(deserialize_with = "unique_keys")]
    pub frequencies: BTreeMap<String, u32>,
    /// Per named component, C_k: the framework lines its instances bring (marginal rule).
    #[serde(deserialize_with = "unique_keys")]
    pub component_lines: BTreeMap<String, usize>,
}

/// The counts of an implementation the baseline holds exactly, by name.
pub const COUNTS: [&str; 9] = [
    "G lines",
    "G tokens",
    "G + D lines",
    "G + D tokens",
    "I lines",
    "I tokens",
    "G copied tokens",
    "C (Table 1) lines",
    "C (all) lines",
];

/// The costs of a change the baseline holds exactly, by name.
pub const CHANGE_COSTS: [&str; 11] = [
    "lines added",
    "lines deleted",
    "tokens added",
    "tokens deleted",
    "files touched",
    "XML elements added",
    "XML elements deleted",
    "F lines needed",
    "T lines needed",
    "L lines needed",
    "D lines needed",
];

fn change_costs(c: &ChangeCost) -> BTreeMap<String, usize> {
    let needed = c.needed.categories().map(|(_, items)| needed_lines(items));
    let values = [
        c.lines.added,
        c.lines.deleted,
        c.tokens.added,
        c.tokens.deleted,
        c.files_touched,
        c.xml_elements.added,
        c.xml_elements.deleted,
        needed[0],
        needed[1],
        needed[2],
        needed[3],
    ];
    CHANGE_COSTS
        .iter()
        .zip(values)
        .map(|(name, value)| (name.to_string(), value))
        .collect()
}

fn counts(i: &super::figures::ImplementationFigures) -> BTreeMap<String, usize> {
    let values = [
        i.new_code.glue,
        i.new_code.glue_tokens,
        i.new_code.glue_and_domain,
        i.new_code.glue_and_domain_tokens,
        i.lines.interface,
        i.tokens.interface,
        i.clones.tokens,
        i.component_lines.table1,
        i.component_lines.all,
    ];
    COUNTS
        .iter()
        .zip(values)
        .map(|(name, value)| (name.to_string(), value))
        .collect()
}

/// A map whose keys must be unique (serde's maps keep the last of duplicate keys).
fn unique_keys<'de, D, V>(deserializer: D) -> Result<BTreeMap<String, V>, D::Error>
where
    D: serde::Deserializer<'de>,
    V: Deserialize<'de>,
{
    struct Unique<V>(std::marker::PhantomData<V>);
    impl<'de, V: Deserialize<'de>> serde::de::Visitor<'de> for Unique<V> {
        type Value = BTreeMap<String, V>;

        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("a map with unique keys")
        }

        fn visit_map<A: serde::de::MapAccess<'de>>(
            self,
            mut map: A,
        ) -> Result<Self::Value, A::Error> {
            let mut out = BTreeMap::new();
            while let Some((key, value)) = map.next_entry::<String, V>()? {
                if out.contains_key(&key) {
                    return Err(serde::de::Error::custom(format!("duplicate key `{key}`")));
                }
                out.insert(key, value);
            }
            Ok(out)
        }
    }
    deserializer.deserialize_map(Unique(std::marker::PhantomData))
}

impl Baseline {
    /// The baseline of `figures`.
    pub fn of(figures: &ReuseFigures) -> Baseline {
        let tasks = figures
            .tasks
            .iter()
            .chain(&figures.variants)
            .map(|t| {
                let implementations = t
                    .implementations
                    .iter()
                    .map(|i| {
                        (
                            i.approach.clone(),
                            BaselineImplementation {
                                ratios: i.rules.iter().map(|r| (r.rule.clone(), r.value)).collect(),
                                counts: counts(i),
                                frequencies: i
                                    .components
                                    .iter()
                                    .map(|c| (c.name.clone(), c.frequency))
                                    .collect(),
                                component_lines: i
                                    .components
                                    .iter()
                                    .map(|c| (c.name.clone(), c.lines))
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
        let changes = figures
            .changes
            .iter()
            .map(|c| {
                let implementations = c
                    .implementations
                    .iter()
                    .map(|cost| {
                        let counts = change_costs(cost);
                        (cost.approach.clone(), BaselineCost { counts })
                    })
                    .collect();
                (c.label(), BaselineChange { implementations })
            })
            .collect();
        Baseline {
            version: BASELINE_VERSION,
            tasks,
            changes,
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
            let show = |v: Option<String>| v.unwrap_or_else(|| "absent".to_string());
            for (count, cb, ca) in sides(&b.counts, &a.counts) {
                if cb != ca {
                    out.push(format!(
                        "{task} {approach} {count}: {} -> {}",
                        show(cb.map(usize::to_string)),
                        show(ca.map(usize::to_string))
                    ));
                }
            }
            for (component, fb, fa) in sides(&b.frequencies, &a.frequencies) {
                if fb != fa {
                    out.push(format!(
                        "{task} {approach} frequency of {component}: {} -> {}",
                        show(fb.map(u32::to_string)),
                        show(fa.map(u32::to_string))
                    ));
                }
            }
            for (component, cb, ca) in sides(&b.component_lines, &a.component_lines) {
                if cb != ca {
                    out.push(format!(
                        "{task} {approach} C_k of {component} (lines): {} -> {}",
                        show(cb.map(usize::to_string)),
                        show(ca.map(usize::to_string))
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
    compare_changes(baseline, current, &mut out);
    out
}

/// The changes of the change costs, each naming the change, the approach and the figure.
fn compare_changes(baseline: &Baseline, current: &Baseline, out: &mut Vec<String>) {
    for (change, before, after) in sides(&baseline.changes, &current.changes) {
        let (before, after) = match (before, after) {
            (Some(b), Some(a)) => (b, a),
            (Some(_), None) => {
                out.push(format!(
                    "change {change}: in the baseline, not measured now"
                ));
                continue;
            }
            (None, _) => {
                out.push(format!(
                    "change {change}: measured now, not in the baseline"
                ));
                continue;
            }
        };
        for (approach, b, a) in sides(&before.implementations, &after.implementations) {
            let (b, a) = match (b, a) {
                (Some(b), Some(a)) => (b, a),
                (Some(_), None) => {
                    out.push(format!(
                        "change {change} {approach}: in the baseline, not measured now"
                    ));
                    continue;
                }
                (None, _) => {
                    out.push(format!(
                        "change {change} {approach}: measured now, not in the baseline"
                    ));
                    continue;
                }
            };
            for (cost, cb, ca) in sides(&b.counts, &a.counts) {
                if cb != ca {
                    let show = |v: Option<&usize>| {
                        v.map_or_else(|| "absent".to_string(), usize::to_string)
                    };
                    out.push(format!(
                        "change {change} {approach} {cost}: {} -> {}",
                        show(cb),
                        show(ca)
                    ));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn baseline(ratio: f64, frequency: u32, order: &[&str]) -> Baseline {
        let implementation = BaselineImplementation {
            ratios: BTreeMap::from([("component".to_string(), Some(ratio))]),
            counts: BTreeMap::from([("G tokens".to_string(), 700)]),
            frequencies: BTreeMap::from([("Sequence".to_string(), frequency)]),
            component_lines: BTreeMap::from([("Sequence".to_string(), 40)]),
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
            changes: BTreeMap::from([(
                "t1 -> t5".to_string(),
                BaselineChange {
                    implementations: BTreeMap::from([(
                        "classical-bt".to_string(),
                        BaselineCost {
                            counts: BTreeMap::from([
                                ("lines added".to_string(), 120),
                                ("files touched".to_string(), 2),
                            ]),
                        },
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
    fn counts_and_component_lines_are_compared_exactly() {
        let base = baseline(0.3, 2, &["a"]);
        let mut current = base.clone();
        let implementation = current
            .tasks
            .get_mut("t1")
            .unwrap()
            .implementations
            .get_mut("classical-bt")
            .unwrap();
        *implementation.counts.get_mut("G tokens").unwrap() += 1;
        *implementation.component_lines.get_mut("Sequence").unwrap() -= 1;
        assert_eq!(
            compare(&base, &current),
            [
                "t1 classical-bt G tokens: 700 -> 701",
                "t1 classical-bt C_k of Sequence (lines): 40 -> 39",
            ]
        );
    }

    #[test]
    fn unknown_and_duplicate_keys_do_not_load() {
        let json = baseline(0.3, 2, &["a"]).to_json();
        let path = std::env::temp_dir().join(format!("baseline-keys-{}.json", std::process::id()));
        let load = |text: &str| {
            std::fs::write(&path, text).unwrap();
            Baseline::load(&path).map_err(|e| format!("{e:#}"))
        };
        assert!(load(&json).is_ok());
        let unknown = json.replacen("\"counts\"", "\"extra\": 1,\n\"counts\"", 1);
        assert!(
            load(&unknown)
                .unwrap_err()
                .contains("unknown field `extra`")
        );
        let duplicate = json.replacen("\"Sequence\": 2", "\"Sequence\": 2,\n\"Sequence\": 3", 1);
        assert!(
            load(&duplicate)
                .unwrap_err()
                .contains("duplicate key `Sequence`")
        );
        let _ = std::fs::remove_file(&path);
    }

    #[test]
    fn a_changed_cost_fails_naming_change_approach_and_figure() {
        let base = baseline(0.3, 2, &["a"]);
        let mut current = base.clone();
        let change = current.changes.get_mut("t1 -> t5").unwrap();
        let cost = change.implementations.get_mut("classical-bt").unwrap();
        *cost.counts.get_mut("lines added").unwrap() += 7;
        cost.counts.remove("files touched");
        assert_eq!(
            compare(&base, &current),
            [
                "change t1 -> t5 classical-bt files touched: 2 -> absent",
                "change t1 -> t5 classical-bt lines added: 120 -> 127",
            ]
        );
        current.changes.clear();
        assert_eq!(
            compare(&base, &current),
            ["change t1 -> t5: in the baseline, not measured now"]
        );
        // a baseline from before the change costs loads with none
        let mut old: serde_json::Value = serde_json::from_str(&base.to_json()).unwrap();
        old.as_object_mut().unwrap().remove("changes");
        let old: Baseline = serde_json::from_value(old).unwrap();
        assert!(old.changes.is_empty());
        assert_eq!(
            compare(&old, &base),
            ["change t1 -> t5: measured now, not in the baseline"]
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
