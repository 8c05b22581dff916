//! Success proportions: the observed rate of successes in trials and its Wilson score
//! interval, the one definition that the report's tables, its data files and its success
//! chart (and the chart's check) all use.
//!
//! For `s` successes in `n` trials, the rate is p = s / n and the 95% Wilson score interval
//! (Wilson 1927) is the set of proportions π the score test does not reject,
//! |p - π| <= z sqrt(π (1 - π) / n) with z = 1.959964, whose ends are
//!
//! ```text
//! (p + z²/2n ± z sqrt(p(1 - p)/n + z²/4n²)) / (1 + z²/n)
//! ```
//!
//! In exact arithmetic the interval lies in [0, 1] and holds p, with its lower end 0 at
//! s = 0 and its upper end 1 at s = n. In floating point either end can miss by an ulp, so
//! [`wilson`] returns the ends clamped to that: a chart or a check that asks whether the
//! interval holds the rate always gets yes.

/// The two-sided 95% normal quantile.
pub(crate) const Z: f64 = 1.959_963_984_540_054;

/// The observed rate `successes / trials`, 0 when there are no trials.
pub fn rate(successes: usize, trials: usize) -> f64 {
    if trials == 0 {
        0.0
    } else {
        successes as f64 / trials as f64
    }
}

/// The 95% Wilson score interval of `successes` in `trials`, as (lower, upper): within
/// [0, 1], holding [`rate`], exactly 0 below at no success and exactly 1 above at all
/// successes; (0, 1) when there are no trials. `successes` above `trials` is taken as
/// `trials`.
pub fn wilson(successes: usize, trials: usize) -> (f64, f64) {
    if trials == 0 {
        return (0.0, 1.0);
    }
    let successes = successes.min(trials);
    let p = rate(successes, trials);
    let n = trials as f64;
    let z2 = Z * Z;
    let denominator = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denominator;
    let half = Z * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / denominator;
    let low = if successes == 0 {
        0.0
    } else {
        (centre - half).clamp(0.0, p)
    };
    let high = if successes == trials {
        1.0
    } else {
        (centre + half).clamp(p, 1.0)
    };
    (low, high)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The score statistic's excess over z at π: negative inside the interval.
    fn score_excess(p: f64, n: f64, pi: f64) -> f64 {
        (p - pi).abs() - Z * (pi * (1.0 - pi) / n).sqrt()
    }

    /// The interval found independently of the closed form: each end by bisection on the
    /// score test, between the rate (inside) and 0 or 1 (outside unless the rate is there).
    fn reference(successes: usize, trials: usize) -> (f64, f64) {
        let (p, n) = (successes as f64 / trials as f64, trials as f64);
        let end = |outside: f64| {
            if score_excess(p, n, outside) <= 0.0 {
                return outside;
            }
            let (mut inside, mut outside) = (p, outside);
            for _ in 0..200 {
                let mid = (inside + outside) / 2.0;
                if score_excess(p, n, mid) <= 0.0 {
                    inside = mid;
                } else {
                    outside = mid;
                }
            }
            (inside + outside) / 2.0
        };
        (end(0.0), end(1.0))
    }

    #[test]
    fn every_count_up_to_500_holds_its_rate_and_matches_the_score_test() {
        for trials in 1..=500 {
            let mut counts = vec![0, 1, trials / 3, trials / 2, (2 * trials) / 3];
            counts.extend([trials - 1, trials]);
            for successes in counts {
                let (low, high) = wilson(successes, trials);
                let p = rate(successes, trials);
                let case = format!("{successes}/{trials}: [{low}, {high}]");
                assert!(0.0 <= low && high <= 1.0, "{case} leaves [0, 1]");
                assert!(low <= p && p <= high, "{case} does not hold {p}");
                if successes == 0 {
                    assert_eq!(low, 0.0, "{case}");
                }
                if successes == trials {
                    assert_eq!(high, 1.0, "{case}");
                }
                let (ref_low, ref_high) = reference(successes, trials);
                assert!(
                    (low - ref_low).abs() < 1e-12 && (high - ref_high).abs() < 1e-12,
                    "{case} against the score test's [{ref_low}, {ref_high}]"
                );
            }
        }
    }

    #[test]
    fn textbook_values() {
        // 50 of 50: [92.9%, 100%]; 48 of 50: [86.5%, 98.9%] (Wilson 1927, z = 1.96).
        let (lo, hi) = wilson(50, 50);
        assert!((lo - 0.9286).abs() < 5e-4 && hi == 1.0, "{lo} {hi}");
        let (lo, hi) = wilson(48, 50);
        assert!(
            (lo - 0.8654).abs() < 5e-4 && (hi - 0.9890).abs() < 5e-4,
            "{lo} {hi}"
        );
    }

    #[test]
    fn the_counts_that_used_to_round_past_the_rate() {
        // 30 of 30 came out one ulp below 1 before the ends were clamped.
        assert_eq!(wilson(30, 30).1, 1.0);
        assert_eq!(wilson(0, 30).0, 0.0);
        assert_eq!(wilson(0, 0), (0.0, 1.0));
        assert_eq!(rate(0, 0), 0.0);
        assert_eq!(wilson(31, 30), wilson(30, 30));
    }
}
