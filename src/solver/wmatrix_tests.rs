//! Tests of [`Sparse`](super::Sparse): against nalgebra's dense LU and a dense
//! elimination in the same order, on small hand-made, random and the plant's patterns, and
//! the refusals that send a matrix to the dense factorisation.

use super::*;
use nalgebra::SMatrix;

/// A 6 × 6 Jacobian whose pattern is a tree (no fill in Markowitz order, fill in
/// the natural one: (5, 0)·(0, 4) would fill (5, 4)).
fn jac_tree() -> [[f64; 6]; 6] {
    let mut j = [[0.0; 6]; 6];
    for i in 0..6 {
        j[i][i] = -1.0 - i as f64;
    }
    j[0][4] = 0.7;
    j[5][0] = -2.0;
    j[2][1] = 0.3;
    j[1][5] = 1.5;
    j[3][2] = -0.4;
    j
}

/// A 4 × 4 Jacobian whose pattern is a cycle 0 → 1 → 2 → 3 → 0: any order fills.
fn jac_cycle() -> [[f64; 4]; 4] {
    let mut j = [[0.0; 4]; 4];
    for i in 0..4 {
        j[i][i] = -2.0 - i as f64;
        j[i][(i + 1) % 4] = 0.5 + i as f64;
    }
    j
}

fn check_against_dense<const N: usize>(jac: &[[f64; N]; N], c: f64, b: [f64; N])
where
    nalgebra::Const<N>: nalgebra::DimMin<nalgebra::Const<N>, Output = nalgebra::Const<N>>,
{
    let mut s = Sparse::new(jac);
    assert!(s.factor(c));
    let w = SMatrix::<f64, N, N>::from_fn(|i, j| f64::from(u8::from(i == j)) - c * jac[i][j]);
    let mut x = b;
    s.solve(&mut x);
    let dense = w.lu().solve(&nalgebra::SVector::<f64, N>::from_row_slice(&b)).expect("regular");
    for i in 0..N {
        assert!((x[i] - dense[i]).abs() < 1e-14, "x[{i}] = {} vs {}", x[i], dense[i]);
    }
}

#[test]
fn solves_like_the_dense_factorisation() {
    check_against_dense(&jac_tree(), 0.37, [1.0, -2.0, 0.5, 3.0, -1.0, 0.25]);
    check_against_dense(&jac_cycle(), 0.8, [0.3, -1.0, 2.0, 0.7]);
}

#[test]
fn markowitz_order_and_fill() {
    // tree: a node with no remaining row or no remaining column entry first (3, then 2, 1,
    // 4, 0, 5), no fill: L {(0,4), (5,0)}, U {(2,1),
    // (1,5), (3,2)} in elimination positions
    let s = Sparse::new(&jac_tree());
    assert_eq!(s.order, [3, 2, 1, 4, 0, 5]);
    assert_eq!(s.counts(), (11, 2, 3));
    // cycle: all costs 1 · 1, natural order; row 3 fills at columns 1 and 2
    let s = Sparse::new(&jac_cycle());
    assert_eq!(s.order, [0, 1, 2, 3]);
    assert_eq!(s.counts(), (8, 3, 3));
    assert_eq!(s.l_cols(3), vec![0, 1, 2]);
}

#[test]
fn a_matrix_that_needs_pivoting_is_refused() {
    // W = I − c·J with W_00 = 0: the fixed order cannot eliminate.
    let c = 0.5;
    let jac = [[1.0 / c, 1.0], [1.0, 0.0]];
    let mut s = Sparse::new(&jac);
    assert!(!s.factor(c));
    // W = [[δ, 1], [1, 1]]: l_10 = 1/δ, u_11 = 1 − 1/δ, |L||U| ≈ 2/δ against max |W| = 1
    let factor_with = |delta: f64| {
        let c = 1.0;
        let jac = [[1.0 - delta, -1.0], [-1.0, 0.0]];
        Sparse::new(&jac).factor(c)
    };
    assert!(factor_with(1e-3), "growth ≈ 2e3");
    assert!(!factor_with(1e-7), "growth ≈ 2e7");
    // a large multiplier without growth is fine: W = [[1, 0], [100, 1]]
    let jac = [[0.0, 0.0], [-200.0, 0.0]];
    assert!(Sparse::new(&jac).factor(0.5), "multiplier 100, no growth");
}

/// xorshift64: a fixed, seedable sequence (no dependency) in [−1, 1).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// A random Jacobian on `pattern` (`true`: a non-zero entry) whose `I − c·J` is strictly
/// diagonally dominant for `c > 0` (`J_ii` below minus the row's off-diagonal sum), so
/// the fixed order needs no pivoting.
fn jac_on<const N: usize>(pattern: &[[bool; N]; N], rng: &mut Rng) -> [[f64; N]; N] {
    let mut j = [[0.0; N]; N];
    for r in 0..N {
        let mut sum = 0.0;
        for c in (0..N).filter(|&c| c != r && pattern[r][c]) {
            j[r][c] = rng.next() * 10.0;
            sum += j[r][c].abs();
        }
        if pattern[r][r] {
            j[r][r] = -sum - 0.5 - rng.next().abs();
        }
    }
    j
}

fn random_pattern<const N: usize>(density: f64, rng: &mut Rng) -> [[bool; N]; N] {
    let mut p = [[false; N]; N];
    for r in 0..N {
        for c in 0..N {
            p[r][c] = r == c || rng.next().abs() < density;
        }
        // (some rows all zero and some only diagonal, as the plant has)
        if rng.next() > 0.8 {
            p[r] = [false; N];
            p[r][r] = rng.next() > 0.0;
        }
    }
    p
}

/// The pattern of the plant's Jacobian at t = 194.7 s of the paper's maneuver (`cargo run
/// --release --bin spectrum -- --pattern`: 106 entries; any mark but `.` is one).
fn plant_pattern() -> [[bool; 25]; 25] {
    const ROWS: [&str; 25] = [
        "Oo.o..OOOO..o...O........",
        "#.#......................",
        "O.O......................",
        "O..oo.OOOO..o...O........",
        "#..#######..O...#........",
        "#..#..####..o...#........",
        "......O..................",
        ".......O.................",
        "o..o..#o#o..o...o..o.....",
        "o..o..o#o#..o...o..o.....",
        "..........O..............",
        "...........O.............",
        "............O............",
        ".........................",
        "..............O..........",
        ".........................",
        "#..O..OOOO..O.O.#...oo...",
        ".........................",
        "..................O......",
        "........oo--.......ooo...",
        "..........oo..o.o..ooo...",
        "........oooo..o.o..ooo...",
        "...................oo...o",
        "...................oo...o",
        ".....................o...",
    ];
    let mut p = [[false; 25]; 25];
    for (r, row) in ROWS.iter().enumerate() {
        for (c, ch) in row.bytes().enumerate() {
            p[r][c] = ch != b'.';
        }
    }
    p
}

/// The factors and the solution by a dense elimination of `W = I − c·J` in `s`'s order,
/// row by row (Doolittle, `l_rk = w_rk · (1/u_kk)`, `w_rj −= l_rk u_kj` for `k` ascending)
/// and the substitutions in the same order: every entry's operations are the sparse
/// kernels' plus terms with a structurally zero factor (exactly ±0), so the results must
/// be equal (`==`) to the sparse ones.
fn check_same_operations<const N: usize>(s: &Sparse<N>, jac: &[[f64; N]; N], c: f64, b: &[f64; N]) {
    let o = |r: usize| usize::from(s.order[r]);
    let mut w = [[0.0; N]; N];
    for r in 0..N {
        for k in 0..N {
            w[r][k] = f64::from(u8::from(r == k)) - c * jac[o(r)][o(k)];
        }
    }
    let mut inv = [0.0; N];
    for r in 0..N {
        for k in 0..r {
            let m = w[r][k] * inv[k];
            w[r][k] = m;
            for j in k + 1..N {
                w[r][j] -= m * w[k][j];
            }
        }
        inv[r] = 1.0 / w[r][r];
    }
    let mut in_slots = [[false; N]; N];
    for r in 0..N {
        for e in usize::from(s.start[r])..usize::from(s.start[r + 1]) {
            let k = usize::from(s.col[e]);
            in_slots[r][k] = true;
            assert!(s.lu[e] == w[r][k], "factor ({r}, {k}): {} vs {}", s.lu[e], w[r][k]);
        }
        for k in (0..N).filter(|&k| !in_slots[r][k]) {
            assert!(w[r][k] == 0.0, "({r}, {k}) outside the filled pattern: {}", w[r][k]);
        }
    }
    let mut z: [f64; N] = core::array::from_fn(|r| b[o(r)]);
    for r in 0..N {
        for k in 0..r {
            z[r] -= w[r][k] * z[k];
        }
    }
    for r in (0..N).rev() {
        let mut v = z[r];
        for j in r + 1..N {
            v -= w[r][j] * z[j];
        }
        z[r] = v * inv[r];
    }
    let mut x = *b;
    s.clone().solve(&mut x);
    for r in 0..N {
        assert!(x[o(r)] == z[r], "x[{}] = {} vs {}", o(r), x[o(r)], z[r]);
    }
}

/// Factors `I − c·J` sparse and checks it against nalgebra's dense LU (partial pivoting)
/// to 1e-12 of the largest `|x_i|`, and against the dense elimination in the same order to
/// the bit.
fn check_both<const N: usize>(s: &mut Sparse<N>, jac: &[[f64; N]; N], c: f64, rng: &mut Rng)
where
    nalgebra::Const<N>: nalgebra::DimMin<nalgebra::Const<N>, Output = nalgebra::Const<N>>,
{
    assert!(s.factor(c), "diagonally dominant: no growth");
    let b: [f64; N] = core::array::from_fn(|_| rng.next());
    let w = SMatrix::<f64, N, N>::from_fn(|i, j| f64::from(u8::from(i == j)) - c * jac[i][j]);
    let dense = w.lu().solve(&nalgebra::SVector::<f64, N>::from_row_slice(&b)).expect("regular");
    let mut x = b;
    s.clone().solve(&mut x);
    let scale = x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for i in 0..N {
        assert!((x[i] - dense[i]).abs() <= 1e-12 * scale, "x[{i}] = {} vs {}", x[i], dense[i]);
    }
    check_same_operations(s, jac, c, &b);
}

#[test]
fn random_patterns_solve_like_the_dense_lu_and_in_the_same_order() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for _ in 0..40 {
        let p25 = random_pattern::<25>(0.12, &mut rng);
        let jac = jac_on(&p25, &mut rng);
        let mut s = Sparse::new(&jac);
        for c in [1e-3, 0.3, 40.0] {
            check_both(&mut s, &jac, c, &mut rng);
        }
        let p40 = random_pattern::<40>(0.04, &mut rng);
        let jac = jac_on(&p40, &mut rng);
        let mut s = Sparse::new(&jac);
        check_both(&mut s, &jac, 2.0, &mut rng);
    }
}

#[test]
fn the_plants_pattern_solves_like_the_dense_lu_and_in_the_same_order() {
    let mut rng = Rng(12345);
    let p = plant_pattern();
    let jac = jac_on(&p, &mut rng);
    let mut s = Sparse::new(&jac);
    // Markowitz order: 52 entries in L, 39 in U off the diagonal, 68 updates
    assert_eq!(s.counts(), (106, 52, 39));
    assert_eq!(s.upd.len, 68);
    for c in [0.005, 0.1, 1.0, 10.0] {
        check_both(&mut s, &jac, c, &mut rng);
    }
    // new values on the kept pattern, a smaller pattern (a new analysis), and back
    let jac2 = jac_on(&p, &mut rng);
    s.rebuild(&jac2);
    check_both(&mut s, &jac2, 0.7, &mut rng);
    let mut q = p;
    q[16] = [false; 25];
    q[4][12] = false;
    let jac3 = jac_on(&q, &mut rng);
    s.rebuild(&jac3);
    check_both(&mut s, &jac3, 0.7, &mut rng);
    s.rebuild(&jac2);
    check_both(&mut s, &jac2, 0.7, &mut rng);
}

#[test]
fn what_does_not_fit_or_is_not_finite_is_refused() {
    let mut rng = Rng(7);
    // a full 20 × 20 pattern: 400 slots, more than the flat factors hold
    let jac = jac_on(&[[true; 20]; 20], &mut rng);
    let mut s = Sparse::new(&jac);
    assert!(!s.fits);
    assert!(!s.factor(0.5));
    assert_eq!(s.counts(), (400, 0, 0));
    // a NaN in J reaches a pivot
    let mut jac = jac_on(&plant_pattern(), &mut rng);
    jac[19][8] = f64::NAN;
    assert!(!Sparse::new(&jac).factor(0.5));
    // a pivot that vanishes on the plant's pattern: row 6 has only its diagonal, W_66 =
    // 1 − c·J_66 = 0
    let mut jac = jac_on(&plant_pattern(), &mut rng);
    jac[6][6] = 2.0;
    assert!(!Sparse::new(&jac).factor(0.5));
}

/// Entries of `L`, of `U` (off the diagonal) and updates of the elimination in `order`.
fn fill_counts<const N: usize>(mask: &[u64; N], order: [u8; N]) -> (u32, u32, u32) {
    let mut pos = [0u8; N];
    for (r, &p) in order.iter().enumerate() {
        pos[usize::from(p)] = r as u8;
    }
    let (filled, upper) = fill(mask, &pos, &order);
    let (mut n_l, mut n_u, mut n_upd) = (0, 0, 0);
    for r in 0..N {
        let mut lower = filled[r] & ((1u64 << r) - 1);
        n_l += lower.count_ones();
        n_u += upper[r].count_ones();
        while lower != 0 {
            n_upd += upper[lower.trailing_zeros() as usize].count_ones();
            lower &= lower - 1;
        }
    }
    (n_l, n_u, n_upd)
}

#[test]
fn markowitz_fills_less_than_minimum_degree_on_the_plants_pattern() {
    let p = plant_pattern();
    let mask: [u64; 25] = core::array::from_fn(|i| (0..25).filter(|&j| p[i][j]).fold(0, |m, j| m | 1 << j));
    assert_eq!(fill_counts(&mask, core::array::from_fn(|i| i as u8)), (71, 58, 288), "natural order");
    assert_eq!(fill_counts(&mask, min_degree(&mask)), (57, 44, 132), "minimum degree");
    assert_eq!(fill_counts(&mask, markowitz(&mask)), (52, 39, 68), "Markowitz");
}

fn mask_of<const N: usize>(p: &[[bool; N]; N]) -> [u64; N] {
    core::array::from_fn(|r| (0..N).filter(|&c| p[r][c]).map(|c| 1u64 << c).sum())
}

#[test]
fn a_covering_pattern_keeps_its_analysis_and_refills_the_values() {
    let mut rng = Rng(99);
    let p = plant_pattern();
    let cover = mask_of(&p);
    let mut s = Sparse::new(&jac_on(&p, &mut rng));
    let (order, upd) = (s.order, s.upd.len);
    // fewer entries (a row and an entry gone): the cover's analysis stays, the values change
    let mut q = p;
    q[16] = [false; 25];
    q[4][12] = false;
    let jac = jac_on(&q, &mut rng);
    s.rebuild_within(&jac, Some(&cover));
    assert_eq!((s.mask, s.order, s.upd.len), (cover, order, upd));
    check_both(&mut s, &jac, 0.7, &mut rng);
    // a cover that misses an entry of J: J's own analysis
    let mut r = p;
    r[13][0] = true;
    let jac = jac_on(&r, &mut rng);
    s.rebuild_within(&jac, Some(&cover));
    assert_eq!(s.mask, mask_of(&r));
    check_both(&mut s, &jac, 0.7, &mut rng);
}

/// Where the cover's Markowitz order is the one of J's own pattern, the covered analysis
/// gives the same solution to the bit (its extra slots hold zeros); where the orders
/// differ, the solutions differ by rounding only.
#[test]
fn a_cover_with_the_same_order_gives_the_same_bits() {
    let mut rng = Rng(0x51ed_270b_a3f4_c2d1);
    let (mut same, mut other) = (0, 0);
    for _ in 0..200 {
        let p = random_pattern::<25>(0.1, &mut rng);
        let mut cover = p;
        for _ in 0..1 {
            let (r, c) = ((rng.next().abs() * 25.0) as usize % 25, (rng.next().abs() * 25.0) as usize % 25);
            cover[r][c] = true;
        }
        let jac = jac_on(&p, &mut rng);
        let exact = Sparse::new(&jac);
        let mut covered = Sparse::new(&jac);
        covered.rebuild_within(&jac, Some(&mask_of(&cover)));
        let (mut a, mut b) = (exact, covered);
        assert!(a.factor(0.4) && b.factor(0.4));
        let rhs: [f64; 25] = core::array::from_fn(|_| rng.next());
        let (mut xa, mut xb) = (rhs, rhs);
        a.solve(&mut xa);
        b.solve(&mut xb);
        if a.order == b.order {
            same += 1;
            assert_eq!(xa, xb, "the same order, the same bits");
        } else {
            other += 1;
            for i in 0..25 {
                assert!((xa[i] - xb[i]).abs() <= 1e-12 * xa[i].abs().max(1.0), "x[{i}]: {} vs {}", xa[i], xb[i]);
            }
        }
    }
    assert!(same > 10 && other > 10, "both cases seen: {same} same order, {other} other");
}
