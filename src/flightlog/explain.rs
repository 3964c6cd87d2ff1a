//! What the logged commands explain of a vehicle's rotation: over every start point, the
//! change in body rate that a model predicts from the commands in one horizon (the torque
//! they imply, integrated) against the change measured, per axis.

/// How much of the measured rotation about one body axis the logged commands explain.
#[derive(Debug, Clone, PartialEq)]
pub struct RateExplained {
    /// Which airframe (`nominal` or `fitted`).
    pub airframe: &'static str,
    /// The body rate: p, q or r.
    pub axis: super::predicted::PredictedState,
    /// The horizon the changes are taken over, s.
    pub horizon_s: f64,
    /// The correlation between the predicted and the measured change in rate (1 when the
    /// commands explain the rotation up to a gain; near 0 when they do not).
    pub correlation: f64,
    /// The least-squares gain of the measured change on the predicted one (1 when the
    /// model's torques are the vehicle's; below 1 when the commands imply more rotation than
    /// the vehicle made).
    pub effective_gain: f64,
    /// The start points with both changes.
    pub starts: usize,
}

/// The correlation and the least-squares gain (with an intercept) of `measured` on
/// `predicted`; NaN for fewer than 3 pairs or a constant series.
pub(crate) fn correlation_and_gain(pairs: &[(f64, f64)]) -> (f64, f64) {
    let n = pairs.len() as f64;
    if pairs.len() < 3 {
        return (f64::NAN, f64::NAN);
    }
    let (mx, my) = pairs
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for (x, y) in pairs {
        sxx += (x - mx) * (x - mx);
        syy += (y - my) * (y - my);
        sxy += (x - mx) * (y - my);
    }
    if sxx <= 0.0 || syy <= 0.0 {
        return (f64::NAN, f64::NAN);
    }
    (sxy / (sxx * syy).sqrt(), sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A measured change that is half the predicted one plus an independent part of equal
    /// variance: gain 0.5 exactly, and correlation 0.5 / sqrt(0.25 + 0.25) = 0.707.
    #[test]
    fn gain_and_correlation_of_a_half_explained_series_by_hand() {
        // x = ±1 alternating in pairs, z = ±0.5 orthogonal to it: y = 0.5 x + z.
        let x = [1.0, 1.0, -1.0, -1.0];
        let z = [0.5, -0.5, 0.5, -0.5];
        let pairs: Vec<(f64, f64)> = x.iter().zip(z).map(|(x, z)| (*x, 0.5 * x + z)).collect();
        let (c, g) = correlation_and_gain(&pairs);
        assert!((g - 0.5).abs() < 1e-12, "{g}");
        assert!((c - 0.5 / 0.5f64.sqrt()).abs() < 1e-12, "{c}");
        assert!(correlation_and_gain(&pairs[..2]).0.is_nan());
    }
}
