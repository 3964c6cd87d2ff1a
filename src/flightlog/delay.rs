//! A delay between a logged command and its effect: the commands, held from row to row, read
//! a fixed time earlier, and averaged over a model step so that the prediction moves
//! smoothly with the delay (a fit can then estimate it).

use crate::airframe::{Throttles, N_ROTORS};

/// The mean over `a..b` s of the row-held commands `u` at times `t` (each row's held until
/// the next; the first before it, the last after it). `b > a`; `t` is increasing.
pub(crate) fn held_mean(t: &[f64], u: &[Throttles], a: f64, b: f64) -> Throttles {
    let mut sum = [0.0; N_ROTORS];
    // The row held at `a`.
    let mut j = t.partition_point(|tj| *tj <= a).saturating_sub(1);
    let mut from = a;
    while from < b {
        let to = t.get(j + 1).map_or(b, |next| next.min(b));
        let to = if to <= from { b } else { to };
        for (s, v) in sum.iter_mut().zip(&u[j]) {
            *s += v * (to - from);
        }
        from = to;
        if j + 1 < t.len() {
            j += 1;
        }
    }
    sum.map(|s| s / (b - a))
}

/// The row at or before `ts` (the first when `ts` is before every row).
pub(crate) fn row_at(t: &[f64], ts: f64) -> usize {
    t.partition_point(|tj| *tj <= ts).saturating_sub(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A step from 0 to 1 at t = 1 s, averaged over windows across it: the share of the
    /// window after the step, to rounding.
    #[test]
    fn the_mean_of_a_held_step_is_the_share_of_the_window_after_it() {
        let t = [0.0, 1.0, 2.0];
        let u = [[0.0; N_ROTORS], [1.0; N_ROTORS], [1.0; N_ROTORS]];
        for (a, b, want) in [
            (0.5, 0.9, 0.0),
            (0.9, 1.1, 0.5),
            (0.75, 1.0, 0.0),
            (1.0, 1.25, 1.0),
            (-1.0, -0.5, 0.0),
            (2.5, 3.0, 1.0),
            (0.8, 1.2, 0.5),
            (0.9, 1.3, 0.75),
        ] {
            let m = held_mean(&t, &u, a, b);
            assert!((m[0] - want).abs() < 1e-12, "{a}..{b}: {m:?}, want {want}");
        }
        assert_eq!(row_at(&t, -1.0), 0);
        assert_eq!(row_at(&t, 1.0), 1);
        assert_eq!(row_at(&t, 5.0), 2);
    }
}
