//! The statistics of the tables: Wilson score intervals for success rates, means, and percentiles by
//! linear interpolation between closest ranks (the "type 7" definition of R and NumPy's default).

/// The normal quantile of a two-sided 95 % interval.
pub const Z95: f64 = 1.959_963_984_540_054;

/// The Wilson score interval of `successes` out of `trials` at normal quantile `z`, as `[low, high]`;
/// `[0, 1]` when there are no trials.
pub fn wilson(successes: usize, trials: usize, z: f64) -> [f64; 2] {
    if trials == 0 {
        return [0.0, 1.0];
    }
    let n = trials as f64;
    let p = successes as f64 / n;
    let z2 = z * z;
    let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
    let half = z / (1.0 + z2 / n) * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    [(centre - half).max(0.0), (centre + half).min(1.0)]
}

/// The mean, `None` for no values.
pub fn mean(values: &[f64]) -> Option<f64> {
    (!values.is_empty()).then(|| values.iter().sum::<f64>() / values.len() as f64)
}

/// The `q` quantile (`0 <= q <= 1`) of `values`, `None` for no values: linear interpolation between the
/// closest ranks of the sorted values.
pub fn percentile(values: &[f64], q: f64) -> Option<f64> {
    if values.is_empty() {
        return None;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let h = (sorted.len() - 1) as f64 * q.clamp(0.0, 1.0);
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    Some(sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 5e-5
    }

    #[test]
    fn wilson_matches_hand_computed_intervals() {
        // 8 of 10: p = 0.8, z^2 = 3.8415; centre = (0.8 + 0.19207) / 1.38415 = 0.71680;
        // half = 1.96 / 1.38415 * sqrt(0.016 + 0.0096037) = 0.22657 -> [0.4902, 0.9433].
        let [lo, hi] = wilson(8, 10, Z95);
        assert!(close(lo, 0.4902) && close(hi, 0.9433), "{lo} {hi}");
        // 10 of 10: [n / (n + z^2), 1] = [10 / 13.8415, 1] = [0.7225, 1].
        let [lo, hi] = wilson(10, 10, Z95);
        assert!(close(lo, 0.7225) && close(hi, 1.0), "{lo} {hi}");
        // 0 of 5: [0, z^2 / (n + z^2)] = [0, 3.8415 / 8.8415] = [0, 0.4345].
        let [lo, hi] = wilson(0, 5, Z95);
        assert!(close(lo, 0.0) && close(hi, 0.4345), "{lo} {hi}");
        assert_eq!(wilson(0, 0, Z95), [0.0, 1.0]);
    }

    #[test]
    fn percentiles_interpolate_between_ranks() {
        let v = [4.0, 1.0, 3.0, 2.0];
        assert_eq!(percentile(&v, 0.5), Some(2.5));
        // h = 3 x 0.95 = 2.85: 3 + 0.85 x (4 - 3).
        assert!(close(percentile(&v, 0.95).unwrap(), 3.85));
        assert_eq!(percentile(&v, 0.0), Some(1.0));
        assert_eq!(percentile(&[7.0], 0.95), Some(7.0));
        assert_eq!(percentile(&[], 0.5), None);
        assert_eq!(mean(&v), Some(2.5));
    }
}
