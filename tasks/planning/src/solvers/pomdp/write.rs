//! Writer of Cassandra's `.pomdp` format: one entry per non-zero probability, rewards as
//! expected immediate rewards `R: a : s : * : * r`. Numbers are written in Rust's shortest
//! round-trip form, so reading the output back gives the same model.

use std::fmt::Write as _;

use super::model::DiscreteModel;
use super::table::{Labels, TableModel};

fn declaration(out: &mut String, key: &str, labels: &Labels) {
    match labels {
        Labels::Count(n) => {
            let _ = writeln!(out, "{key}: {n}");
        }
        Labels::Names(names) => {
            let _ = writeln!(out, "{key}: {}", names.join(" "));
        }
    }
}

/// Writes `model` in the `.pomdp` format.
pub fn write_pomdp(model: &TableModel) -> String {
    let mut out = String::new();
    let (ns, na) = (model.num_states(), model.num_actions());
    let states = model.state_labels();
    let actions = model.action_labels();
    let observations = model.observation_labels();
    let _ = writeln!(out, "discount: {}", DiscreteModel::discount(model));
    out.push_str("values: reward\n");
    declaration(&mut out, "states", states);
    declaration(&mut out, "actions", actions);
    declaration(&mut out, "observations", observations);
    out.push_str("start:");
    for p in model.initial_belief() {
        let _ = write!(out, " {p}");
    }
    out.push('\n');
    for a in 0..na {
        let an = actions.name(a);
        for s in 0..ns {
            let sn = states.name(s);
            for &(e, p) in model.transitions(s, a) {
                let _ = writeln!(out, "T: {an} : {sn} : {} {p}", states.name(e));
            }
        }
    }
    for a in 0..na {
        let an = actions.name(a);
        for e in 0..ns {
            let en = states.name(e);
            for &(o, p) in model.observations(a, e) {
                let _ = writeln!(out, "O: {an} : {en} : {} {p}", observations.name(o));
            }
        }
    }
    for a in 0..na {
        let an = actions.name(a);
        for s in 0..ns {
            let r = model.reward(s, a);
            if r != 0.0 {
                let _ = writeln!(out, "R: {an} : {} : * : * {r}", states.name(s));
            }
        }
    }
    out
}
