//! The stiff method's forward-difference Jacobian by the column groups of a **known pattern**:
//! the union of the patterns of every column-by-column estimate formed so far. It is part of
//! the method's one Jacobian policy, owned by [`rosenbrock::Work`](super::rosenbrock::Work)
//! (which decides *when* to refresh); this module decides *how*: with a known pattern one
//! right-hand side per column group suffices ([`column_groups`](super::fdjac::column_groups),
//! Curtis, Powell, Reid 1974), and the full estimate (N right-hand sides) is formed only:
//! * at the first refresh, and at the first after an event, a reset or a change of method
//!   (the topology, and with it the coupling between states, may have changed);
//! * every [`FULL_EVERY`]-th refresh (a new entry in a row that a group covers cannot be told
//!   apart from the group's own entry; this bounds how long one can go unseen);
//! * when the grouped estimate finds a row changing outside its groups' rows (a new entry);
//! * for systems of more than 53 states (a row mask must fit an f64 word of the carried state).
//!
//! Each full estimate's non-zero entries are added to the pattern (it only grows), so the
//! grouped estimate equals the column-by-column one entry for entry while the system's
//! dependencies stay within the pattern. `∂f/∂t` is formed by one more right-hand side at
//! every refresh, except for a system that declares its right-hand side independent of `t`
//! ([`System::autonomous`], as the plant does): its `∂f/∂t` is 0 exactly, with no
//! evaluation (the difference gave exactly 0 there too). The pattern is part
//! of the solver's carried state ([`KnownPattern::save`]) so that a restored FMU state
//! continues bit for bit.

use super::fdjac::{columns_fd, columns_grouped, time_derivative};
use super::wmatrix::nonzero_rows;
use super::System;

/// Refreshes after which the next is a full column-by-column estimate even without an event.
pub const FULL_EVERY: u32 = 8;
/// Largest dimension for which the pattern is kept (row masks below 2^53, exact in f64).
const MAX_N: usize = 53;

/// The known pattern and when the next full estimate is due.
#[derive(Clone, Debug, PartialEq)]
pub struct KnownPattern<const N: usize> {
    /// Row `i`'s columns that were non-zero in some full estimate (bits; unused for N > 53).
    rows: [u64; N],
    /// The next refresh is a full estimate.
    full_due: bool,
    /// Grouped refreshes since the last full one.
    since_full: u32,
}

impl<const N: usize> Default for KnownPattern<N> {
    fn default() -> Self {
        KnownPattern { rows: [0; N], full_due: true, since_full: 0 }
    }
}

impl<const N: usize> KnownPattern<N> {
    /// Words of [`KnownPattern::save`]: the N row masks, then the flag and the counter.
    pub const WORDS: usize = N + 2;

    /// The next refresh forms the full estimate (after an event, a reset, a method change).
    pub fn due(&mut self) {
        self.full_due = true;
    }

    /// The known pattern (row `i`'s columns as bits), if there is one (`None` before the
    /// first estimate and for more than 53 states).
    pub fn rows(&self) -> Option<&[u64; N]> {
        (N <= MAX_N && self.rows.iter().any(|&m| m != 0)).then_some(&self.rows)
    }

    /// The forward-difference Jacobian and `f_t` at the point `(t, y, f(t, y))`: grouped by
    /// the known pattern or column by column (module documentation). Right-hand sides are
    /// counted in `n_rhs`.
    pub fn estimate<S: System<N>>(
        &mut self,
        sys: &S,
        (t, y, f0): (f64, &[f64; N], &[f64; N]),
        (jac, f_t): (&mut [[f64; N]; N], &mut [f64; N]),
        n_rhs: &mut u64,
    ) -> Result<(), String> {
        if sys.autonomous() {
            *f_t = [0.0; N];
        } else {
            time_derivative(sys, t, y, f0, f_t, n_rhs)?;
        }
        let grouped = !self.full_due
            && self.since_full < FULL_EVERY
            && self.rows().is_some()
            && columns_grouped(sys, (t, y, f0), &self.rows, jac, n_rhs)?;
        if grouped {
            self.since_full += 1;
            return Ok(());
        }
        columns_fd(sys, t, y, f0, jac, n_rhs)?;
        if N <= MAX_N {
            for (mask, new) in self.rows.iter_mut().zip(nonzero_rows(jac)) {
                *mask |= new;
            }
        }
        self.full_due = false;
        self.since_full = 0;
        Ok(())
    }

    /// The carried state as f64 words (masks below 2^53, exact).
    pub fn save(&self) -> Vec<f64> {
        let mut out: Vec<f64> = self.rows.iter().map(|&m| m as f64).collect();
        out.push(f64::from(u8::from(self.full_due)));
        out.push(f64::from(self.since_full));
        out
    }

    /// Restores [`KnownPattern::save`]; refuses a mask, flag or counter that is not a whole
    /// number in its range.
    pub fn restore(&mut self, w: &[f64]) -> Result<(), String> {
        if w.len() != Self::WORDS {
            return Err(format!("Jacobian pattern state: {} words, expected {}", w.len(), Self::WORDS));
        }
        let word = |x: f64, max: f64| (x.fract() == 0.0 && (0.0..=max).contains(&x)).then_some(x);
        let mut rows = [0u64; N];
        let max_mask = 2f64.powi(N.min(MAX_N) as i32) - 1.0;
        for (r, &x) in rows.iter_mut().zip(w) {
            *r = word(x, max_mask).ok_or("Jacobian pattern state: invalid row mask")? as u64;
        }
        let full_due = word(w[N], 1.0).ok_or("Jacobian pattern state: invalid flag")? == 1.0;
        let since = word(w[N + 1], f64::from(u32::MAX)).ok_or("Jacobian pattern state: invalid counter")?;
        *self = KnownPattern { rows, full_due, since_full: since as u32 };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::fdjac::jacobian_fd;

    /// `f_0 = y0² + y2`, `f_1 = 3 y1`, `f_2 = sin y0 − y3`, `f_3 = y1 y3 + c t`.
    struct Four(f64);

    impl System<4> for Four {
        fn rhs(&self, t: f64, y: &[f64; 4], d: &mut [f64; 4]) -> Result<(), String> {
            d[0] = y[0] * y[0] + y[2];
            d[1] = 3.0 * y[1];
            d[2] = y[0].sin() - y[3];
            d[3] = y[1] * y[3] + self.0 * t;
            Ok(())
        }
    }

    /// One estimate at t = 0.5: (jac, f_t, right-hand sides spent).
    fn refresh(sys: &Four, p: &mut KnownPattern<4>, y: &[f64; 4]) -> ([[f64; 4]; 4], [f64; 4], u64) {
        let (mut f0, mut jac, mut f_t, mut n) = ([0.0; 4], [[0.0; 4]; 4], [0.0; 4], 0);
        sys.rhs(0.5, y, &mut f0).unwrap();
        p.estimate(sys, (0.5, y, &f0), (&mut jac, &mut f_t), &mut n).unwrap();
        (jac, f_t, n)
    }

    fn column_by_column(sys: &Four, y: &[f64; 4]) -> ([[f64; 4]; 4], [f64; 4]) {
        let (mut f0, mut jac, mut ft, mut n) = ([0.0; 4], [[0.0; 4]; 4], [0.0; 4], 0);
        sys.rhs(0.5, y, &mut f0).unwrap();
        jacobian_fd(sys, 0.5, y, &f0, &mut jac, &mut ft, &mut n).unwrap();
        (jac, ft)
    }

    #[test]
    fn full_first_then_grouped_with_the_same_entries_then_full_when_due() {
        let mut p = KnownPattern::default();
        let y = [0.3, -1.2, 2.0, 0.7];
        // first refresh: column by column (4) and the time derivative (1)
        let (jac, ft, n) = refresh(&Four(0.0), &mut p, &y);
        assert_eq!(((jac, ft), n), (column_by_column(&Four(0.0), &y), 5));
        // at another point: 2 groups ({0, 1}, {2, 3}) and the time derivative, the same entries
        let y2 = [0.9, 0.4, -1.0, 2.5];
        let (jac, ft, n) = refresh(&Four(0.0), &mut p, &y2);
        assert_eq!(((jac, ft), n), (column_by_column(&Four(0.0), &y2), 3));
        // after an event: column by column again
        p.due();
        assert_eq!(refresh(&Four(0.0), &mut p, &y2).2, 5);
        for _ in 0..FULL_EVERY {
            assert_eq!(refresh(&Four(0.0), &mut p, &y2).2, 3);
        }
        assert_eq!(refresh(&Four(0.0), &mut p, &y2).2, 5, "every FULL_EVERY-th refresh is full");
    }

    #[test]
    fn a_new_entry_gives_the_full_estimate_and_joins_the_pattern() {
        let mut p = KnownPattern::default();
        // y1 = y3 = 0: row 3 has no entry yet
        let (jac, _, _) = refresh(&Four(0.0), &mut p, &[0.3, 0.0, 2.0, 0.0]);
        assert_eq!(jac[3], [0.0; 4]);
        let y = [0.3, -1.2, 2.0, 0.7];
        let (jac, _, n) = refresh(&Four(0.0), &mut p, &y);
        assert_eq!(jac, column_by_column(&Four(0.0), &y).0);
        assert!(n > 5, "the grouped try, then column by column: {n}");
        assert_eq!(refresh(&Four(0.0), &mut p, &y).2, 3, "row 3's entries are known now");
    }

    #[test]
    fn a_time_dependent_system_gets_its_time_derivative_with_the_grouped_estimate() {
        let mut p = KnownPattern::default();
        let y = [0.3, -1.2, 2.0, 0.7];
        refresh(&Four(1.0), &mut p, &y);
        let (jac, ft, n) = refresh(&Four(1.0), &mut p, &y);
        assert_eq!(n, 3, "grouped");
        assert_eq!((jac, ft), column_by_column(&Four(1.0), &y));
        assert!(ft[3] != 0.0, "∂f_3/∂t = 1: {ft:?}");
    }

    /// [`Four`] without its `t` term, declared autonomous.
    struct Auto;

    impl System<4> for Auto {
        fn rhs(&self, t: f64, y: &[f64; 4], d: &mut [f64; 4]) -> Result<(), String> {
            Four(0.0).rhs(t, y, d)
        }
        fn autonomous(&self) -> bool {
            true
        }
    }

    #[test]
    fn an_autonomous_system_gets_f_t_zero_without_an_evaluation() {
        let y = [0.3, -1.2, 2.0, 0.7];
        let (mut p, mut q) = (KnownPattern::default(), KnownPattern::default());
        for _ in 0..2 {
            let (mut f0, mut jac, mut f_t, mut n) = ([0.0; 4], [[0.0; 4]; 4], [1.0; 4], 0);
            Auto.rhs(0.5, &y, &mut f0).unwrap();
            p.estimate(&Auto, (0.5, &y, &f0), (&mut jac, &mut f_t), &mut n).unwrap();
            let (jac_t, ft_t, n_t) = refresh(&Four(0.0), &mut q, &y);
            assert_eq!((jac, f_t), (jac_t, ft_t), "the same estimate, f_t = 0");
            assert_eq!(n + 1, n_t, "one evaluation fewer: {n} against {n_t}");
        }
    }

    #[test]
    fn the_pattern_state_round_trips_and_bad_words_are_refused() {
        let mut p = KnownPattern::default();
        refresh(&Four(0.0), &mut p, &[0.3, -1.2, 2.0, 0.7]);
        refresh(&Four(0.0), &mut p, &[0.3, -1.2, 2.0, 0.7]);
        let mut q = KnownPattern::default();
        q.restore(&p.save()).unwrap();
        assert_eq!(q, p);
        for (k, bad) in [(0, 0.5), (1, 16.0), (4, 2.0), (5, -1.0)] {
            let mut broken = p.save();
            broken[k] = bad;
            assert!(q.restore(&broken).is_err(), "word {k} = {bad}");
        }
        assert!(q.restore(&p.save()[..3]).is_err());
    }
}
