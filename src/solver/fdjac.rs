//! Forward-difference Jacobians for the stiff method ([`rosenbrock`](super::rosenbrock)):
//! column by column ([`jacobian_fd`], N + 1 right-hand sides) or by groups of columns that
//! share no row of a known pattern ([`columns_grouped`], one right-hand side per group).
//!
//! **Grouping** (Curtis, Powell, Reid, "On the estimation of sparse Jacobian matrices",
//! J. Inst. Maths Applics 13 (1974) 117–119): two columns whose non-zero rows are disjoint
//! can be perturbed together, each row's change then belongs to the one column of the group
//! that has an entry in that row. The groups are formed greedily in column order (a column
//! joins the first group it does not conflict with). The pattern is the method's known one
//! ([`fdpattern`](super::fdpattern): the union of the full estimates' exactly non-zero
//! entries). A row that changes although no column of the group has
//! an entry in it reveals a new entry: the grouped estimate is abandoned (`Ok(false)`) and
//! the caller forms the full one. A new entry in a row that the group does cover cannot be
//! told apart and is added to that row's entry: the estimate is then wrong in that entry,
//! as a kept Jacobian is wrong in every entry that changed since it was formed; the stiff
//! method is a W-method (its order holds with any matrix) and forms a full Jacobian at
//! least every 8th refresh and after every event, which bounds how long such an entry can
//! go unseen.

#![allow(clippy::needless_range_loop)] // row and column indices, as the formulas write them

use super::System;

/// The increment of component `y` (`√ε · max(|y|, 1)`, then the one actually represented).
fn increment(y: f64) -> (f64, f64) {
    let yp = y + f64::EPSILON.sqrt() * y.abs().max(1.0);
    (yp, yp - y)
}

/// `f_t ≈ (f(t + δ_t, y) − f0)/δ_t`, `δ_t = √ε · max(|t|, 1)` (one right-hand side).
pub(super) fn time_derivative<S: System<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    f0: &[f64; N],
    f_t: &mut [f64; N],
    n_rhs: &mut u64,
) -> Result<(), String> {
    let dt = f64::EPSILON.sqrt() * t.abs().max(1.0);
    let dt = (t + dt) - t;
    let mut fp = [0.0; N];
    *n_rhs += 1;
    sys.rhs(t + dt, y, &mut fp)?;
    for i in 0..N {
        f_t[i] = (fp[i] - f0[i]) / dt;
    }
    Ok(())
}

/// Forward-difference Jacobian `jac[i][j] ≈ ∂f_i/∂y_j` at `(t, y)` with `f0 = f(t, y)`,
/// increments `δ_j = √ε · max(|y_j|, 1)`, and `f_t ≈ (f(t + δ_t, y) − f0)/δ_t`. N + 1
/// right-hand sides (counted in `n_rhs`).
pub fn jacobian_fd<S: System<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    f0: &[f64; N],
    jac: &mut [[f64; N]; N],
    f_t: &mut [f64; N],
    n_rhs: &mut u64,
) -> Result<(), String> {
    columns_fd(sys, t, y, f0, jac, n_rhs)?;
    time_derivative(sys, t, y, f0, f_t, n_rhs)
}

/// The columns of [`jacobian_fd`] (N right-hand sides), without `f_t`.
pub(super) fn columns_fd<S: System<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    f0: &[f64; N],
    jac: &mut [[f64; N]; N],
    n_rhs: &mut u64,
) -> Result<(), String> {
    let mut yp = *y;
    let mut fp = [0.0; N];
    for j in 0..N {
        let (yj, d) = increment(y[j]);
        yp[j] = yj;
        *n_rhs += 1;
        sys.rhs(t, &yp, &mut fp)?;
        for i in 0..N {
            jac[i][j] = (fp[i] - f0[i]) / d;
        }
        yp[j] = y[j];
    }
    Ok(())
}

/// Column groups of the pattern `rows` (row `i`'s non-zero columns as bits; `N ≤ 64`):
/// `(groups, n)`, group `g < n` a bit mask of columns.
pub fn column_groups<const N: usize>(rows: &[u64; N]) -> ([u64; N], usize) {
    let mut col_rows = [0u64; N];
    for i in 0..N {
        let mut m = rows[i];
        while m != 0 {
            col_rows[m.trailing_zeros() as usize] |= 1 << i;
            m &= m - 1;
        }
    }
    let (mut groups, mut covered, mut n) = ([0u64; N], [0u64; N], 0);
    for j in 0..N {
        let g = (0..n).find(|&g| covered[g] & col_rows[j] == 0).unwrap_or(n);
        if g == n {
            n += 1;
        }
        groups[g] |= 1 << j;
        covered[g] |= col_rows[j];
    }
    (groups, n)
}

/// The columns of the forward-difference Jacobian of [`jacobian_fd`] estimated by the column
/// groups of the pattern `rows` ([`column_groups`]; `N ≤ 64`): one right-hand side per group,
/// without `f_t` ([`time_derivative`]). Entries outside the pattern are 0. `Ok(false)` if a
/// row outside a group's rows changed (a new entry; `jac` is then incomplete and the caller
/// forms the full one). The point is `(t, y, f(t, y))`.
pub(super) fn columns_grouped<S: System<N>, const N: usize>(
    sys: &S,
    (t, y, f0): (f64, &[f64; N], &[f64; N]),
    rows: &[u64; N],
    jac: &mut [[f64; N]; N],
    n_rhs: &mut u64,
) -> Result<bool, String> {
    let (groups, n) = column_groups(rows);
    *jac = [[0.0; N]; N];
    let mut yp = *y;
    let mut fp = [0.0; N];
    for &group in &groups[..n] {
        // the perturbed columns, their increments, and which column owns each row
        let mut d = [0.0; N];
        let mut owner = [usize::MAX; N];
        let mut m = group;
        while m != 0 {
            let j = m.trailing_zeros() as usize;
            (yp[j], d[j]) = increment(y[j]);
            m &= m - 1;
        }
        for i in 0..N {
            let mut cols = rows[i] & group;
            if cols != 0 {
                owner[i] = cols.trailing_zeros() as usize;
                cols &= cols - 1;
                debug_assert_eq!(cols, 0, "groups share no row");
            }
        }
        *n_rhs += 1;
        sys.rhs(t, &yp, &mut fp)?;
        for i in 0..N {
            let df = fp[i] - f0[i];
            match owner[i] {
                usize::MAX if df != 0.0 => return Ok(false),
                usize::MAX => {}
                j => jac[i][j] = df / d[j],
            }
        }
        let mut m = group;
        while m != 0 {
            let j = m.trailing_zeros() as usize;
            yp[j] = y[j];
            m &= m - 1;
        }
    }
    Ok(true)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `f_0 = y0² + y2`, `f_1 = 3 y1`, `f_2 = sin y0 − y3`, `f_3 = y1 y3 + t`.
    struct Four;

    impl System<4> for Four {
        fn rhs(&self, t: f64, y: &[f64; 4], d: &mut [f64; 4]) -> Result<(), String> {
            d[0] = y[0] * y[0] + y[2];
            d[1] = 3.0 * y[1];
            d[2] = y[0].sin() - y[3];
            d[3] = y[1] * y[3] + t;
            Ok(())
        }
    }

    fn masks(jac: &[[f64; 4]; 4]) -> [u64; 4] {
        let mut m = [0u64; 4];
        for i in 0..4 {
            for j in 0..4 {
                if jac[i][j] != 0.0 {
                    m[i] |= 1 << j;
                }
            }
        }
        m
    }

    #[test]
    fn grouped_estimate_equals_the_column_by_column_one_with_fewer_evaluations() {
        let (t, y) = (0.5, [0.3, -1.2, 2.0, 0.7]);
        let mut f0 = [0.0; 4];
        Four.rhs(t, &y, &mut f0).unwrap();
        let (mut full, mut ft_full, mut n_full) = ([[0.0; 4]; 4], [0.0; 4], 0);
        jacobian_fd(&Four, t, &y, &f0, &mut full, &mut ft_full, &mut n_full).unwrap();
        let rows = masks(&full);
        // pattern: row 0 {0, 2}, row 1 {1}, row 2 {0, 3}, row 3 {1, 3}: groups {0, 1}, {2, 3}
        let (groups, n) = column_groups(&rows);
        assert_eq!(&groups[..n], &[0b0011, 0b1100]);
        let (mut grouped, mut ft, mut n_grouped) = ([[0.0; 4]; 4], [0.0; 4], 0);
        assert!(columns_grouped(&Four, (t, &y, &f0), &rows, &mut grouped, &mut n_grouped).unwrap());
        time_derivative(&Four, t, &y, &f0, &mut ft, &mut n_grouped).unwrap();
        assert_eq!((n_full, n_grouped), (5, 3));
        // each row's change comes from its one perturbed column: the same differences
        assert_eq!(grouped, full);
        assert_eq!(ft, ft_full);
    }

    #[test]
    fn a_new_entry_outside_the_groups_rows_is_detected() {
        let (t, y) = (0.0, [0.3, -1.2, 2.0, 0.7]);
        let mut f0 = [0.0; 4];
        Four.rhs(t, &y, &mut f0).unwrap();
        // a pattern that lacks row 3 entirely (as if formed where y1 = 0 and y3 = 0)
        let rows = [0b0101, 0b0010, 0b1001, 0];
        let (mut jac, mut n) = ([[0.0; 4]; 4], 0);
        assert!(!columns_grouped(&Four, (t, &y, &f0), &rows, &mut jac, &mut n).unwrap());
    }
}
