//! The stiff method's sparse LU: the symbolic side of [`Sparse`](super::wmatrix::Sparse)'s
//! analysis — the elimination order (Markowitz on the diagonal, [`markowitz`]; minimum degree
//! for comparison in the tests) and the filled pattern it leaves ([`fill`]), on patterns kept
//! as bit masks (docs/performance.md §5.1). Moved out of `wmatrix.rs` as it was.

#![allow(clippy::needless_range_loop)] // row and column indices, as the formulas write them

/// The filled pattern of `mask` in elimination positions (`pos`, `order`): each row's
/// entries (`filled`) and its `U` entries (`upper`).
pub(super) fn fill<const N: usize>(mask: &[u64; N], pos: &[u8; N], order: &[u8; N]) -> ([u64; N], [u64; N]) {
    let permute = |m: u64| {
        let (mut m, mut out) = (m, 0u64);
        while m != 0 {
            out |= 1 << pos[m.trailing_zeros() as usize];
            m &= m - 1;
        }
        out
    };
    let mut filled = [0u64; N];
    let mut upper = [0u64; N];
    for r in 0..N {
        let below = (1u64 << r) - 1;
        let mut row = permute(mask[usize::from(order[r])]) | (1 << r);
        let mut done = 0u64;
        loop {
            let pending = row & below & !done;
            if pending == 0 {
                break;
            }
            let k = pending.trailing_zeros() as usize;
            done |= 1 << k;
            row |= upper[k];
        }
        upper[r] = row & !below & !(1u64 << r);
        filled[r] = row;
    }
    (filled, upper)
}

/// Markowitz order of the pattern `mask` (row `i`'s columns as bits) with the pivots on the
/// diagonal: repeatedly eliminates the remaining node `v` with the smallest product
/// `(r_v − 1)(c_v − 1)` of its remaining row and column counts (the lowest index on ties)
/// and adds the fill its elimination makes, `(i, j)` for each remaining `i` with an entry
/// in column `v` and `j` in row `v` (Duff–Erisman–Reid, "Direct Methods for Sparse
/// Matrices", §7.2, on the unsymmetric pattern: on the maneuver's Jacobian 91 entries of `L`
/// and `U` off the diagonal and 68 updates where the symmetrised minimum-degree order,
/// [`min_degree`], gives 101 and 132).
pub(super) fn markowitz<const N: usize>(mask: &[u64; N]) -> [u8; N] {
    // (row i's and column j's off-diagonal entries as bits)
    let mut rc = ([0u64; N], [0u64; N]);
    for i in 0..N {
        rc.0[i] = mask[i] & !(1u64 << i);
        for j in bits(rc.0[i]) {
            rc.1[j] |= 1 << i;
        }
    }
    greedy_order(
        &mut rc,
        |(row, col), v, left| (row[v] & left).count_ones() * (col[v] & left).count_ones(),
        |(row, col), v, left| {
            let (r, c) = (row[v] & left, col[v] & left);
            for i in bits(c) {
                row[i] |= r & !(1u64 << i);
            }
            for j in bits(r) {
                col[j] |= c & !(1u64 << j);
            }
        },
    )
}

/// Minimum-degree order of the pattern `mask` (row `i`'s columns as bits) made symmetric:
/// repeatedly eliminates the remaining node with the fewest remaining neighbours (the lowest
/// index on ties) and joins its neighbours into a clique (the fill its elimination makes).
/// The order before the minimum-degree one (docs/performance.md §5.1), kept to compare [`markowitz`] with.
#[cfg(test)]
pub(super) fn min_degree<const N: usize>(mask: &[u64; N]) -> [u8; N] {
    let mut adj = [0u64; N];
    for i in 0..N {
        let m = mask[i] & !(1u64 << i);
        adj[i] |= m;
        for j in bits(m) {
            adj[j] |= 1 << i;
        }
    }
    greedy_order(
        &mut adj,
        |adj, v, left| (adj[v] & left).count_ones(),
        |adj, v, left| {
            let clique = adj[v] & left;
            for a in bits(clique) {
                adj[a] |= clique & !(1u64 << a);
            }
        },
    )
}

/// A greedy elimination order: repeatedly the remaining node of the least `cost(state, v,
/// remaining)` (the lowest index on ties), then `eliminate(state, v, remaining after v)`.
fn greedy_order<S, const N: usize>(
    state: &mut S,
    cost: fn(&S, usize, u64) -> u32,
    eliminate: fn(&mut S, usize, u64),
) -> [u8; N] {
    let mut order = [0u8; N];
    let mut left: u64 = if N == 64 { u64::MAX } else { (1u64 << N) - 1 };
    for slot in order.iter_mut() {
        let mut best = (u32::MAX, 0usize);
        for v in bits(left) {
            let c = cost(state, v, left);
            if c < best.0 {
                best = (c, v);
            }
        }
        let v = best.1;
        left &= !(1u64 << v);
        eliminate(state, v, left);
        *slot = v as u8;
    }
    order
}

/// The indices of `m`'s set bits, ascending.
fn bits(mut m: u64) -> impl Iterator<Item = usize> {
    core::iter::from_fn(move || {
        (m != 0).then(|| {
            let i = m.trailing_zeros() as usize;
            m &= m - 1;
            i
        })
    })
}
