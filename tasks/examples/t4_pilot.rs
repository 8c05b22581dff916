//! Task 4's pilot of the chase (`docs/results.md`, issue 30): per seed, one line of the
//! comparison driver's episode with one chooser (the greedy chase, DESPOT's default policy
//! alone on the whole belief, or DESPOT with a trial count) beside the greedy chase's on the
//! same seed, as the report sets them: caught, catch time, first sight, the greedy chase's
//! catch time, their ratio, planning CPU seconds, plans, and the observation model's mean
//! log-likelihood per look against the simulator (beside a uniform choice of the 25
//! readings, -3.219). A last line sums the seeds up as the report's comparison does: the
//! ratio's mean with its 95% normal interval over the seeds, its median and the seeds below
//! 1, over the seeds both caught. With DESPOT at `domain::TRIALS` the driver takes the
//! implementations' decisions, so the figures are the report's.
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
    let (mut ratios, mut caught, mut cpu) = (Vec::new(), 0, Vec::new());
    for seed in from..to {
        let d = drive(seed, chooser)?;
        let greedy = match chooser {
            Chooser::Greedy => d.time_to_catch,
            _ => drive(seed, Chooser::Greedy)?.time_to_catch,
        };
        let ratio = d.time_to_catch.zip(greedy).map(|(t, g)| t / g);
        ratios.extend(ratio.filter(|_| d.success));
        caught += usize::from(d.success);
        cpu.push(d.planning.as_secs_f64());
        let (ll, looks) = d.reading_log_likelihood;
        println!(
            "{seed} {} {} {} greedy {} ratio {} cpu {:.3} plans {} reading-ll/look {:.3} looks {looks}",
            d.success,
            time(d.time_to_catch),
            time(d.time_to_first_sight),
            time(greedy),
            ratio.map_or("-".to_owned(), |r| format!("{r:.3}")),
            d.planning.as_secs_f64(),
            d.plans,
            ll / looks.max(1) as f64,
        );
    }
    let n = ratios.len() as f64;
    let mean = ratios.iter().sum::<f64>() / n;
    let sd = (ratios.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let half = 1.959_963_984_540_054 * sd / n.sqrt();
    ratios.sort_by(f64::total_cmp);
    let k = ratios.len();
    let median = (ratios[(k - 1) / 2] + ratios[k / 2]) / 2.0;
    println!(
        "caught {caught}/{} ratio mean {mean:.3} [{:.3}, {:.3}] median {median:.3} below 1: {} \
         planning cpu mean {:.3} max {:.3}",
        to - from,
        mean - half,
        mean + half,
        ratios.iter().filter(|&&r| r < 1.0).count(),
        cpu.iter().sum::<f64>() / cpu.len() as f64,
        cpu.iter().copied().fold(0.0, f64::max),
    );
    Ok(())
}
