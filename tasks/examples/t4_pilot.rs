//! Task 4's pilot of the chase (`docs/results.md`, issue 30): per seed, one line of the
//! comparison driver's episode with one chooser (the greedy chase, DESPOT's default policy
//! alone on the whole belief, or DESPOT with a trial count): caught, catch time, first
//! sight, planning CPU seconds, plans, and the observation model's mean log-likelihood per
//! look against the simulator (beside a uniform choice of the 25 readings, -3.219).
//!
//! `cargo run --release -p tasks --example t4_pilot -- FROM TO CHOOSER` with CHOOSER one of
//! `greedy`, `default` or a trial count.

use tasks::t4_chasing::driver::{Chooser, drive};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: t4_pilot FROM TO greedy|default|TRIALS";
    let [from, to, chooser] = args.as_slice() else {
        return Err(usage.into());
    };
    let from: u64 = from.parse().map_err(|e| format!("FROM {from:?}: {e}"))?;
    let to: u64 = to.parse().map_err(|e| format!("TO {to:?}: {e}"))?;
    let chooser = match chooser.as_str() {
        "greedy" => Chooser::Greedy,
        "default" => Chooser::DefaultPolicy,
        n => Chooser::Despot(
            n.parse()
                .map_err(|e| format!("CHOOSER {n:?}: {e}; {usage}"))?,
        ),
    };
    let time = |t: Option<f64>| t.map_or("-".to_owned(), |t| format!("{t:.2}"));
    for seed in from..to {
        let d = drive(seed, chooser)?;
        let (ll, looks) = d.reading_log_likelihood;
        println!(
            "{seed} {} {} {} {:.3} {} reading-ll/look {:.3} looks {looks}",
            d.success,
            time(d.time_to_catch),
            time(d.time_to_first_sight),
            d.planning.as_secs_f64(),
            d.plans,
            ll / looks.max(1) as f64,
        );
    }
    Ok(())
}
