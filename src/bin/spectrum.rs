//! The eigenvalues that set the step on the paper's maneuver (docs/performance.md): at a few
//! points of the run, the spectrum of the plant's Jacobian (forward differences, as the
//! stiff method forms it), the fastest modes, the step that Merson's stability limit allows
//! for them, and the steps RKM (solver.method = 0) and ROS34PW2 (solver.method = 1) took
//! there at the default tolerances with 0.1 s communication steps.
//!
//! `cargo run --release --bin spectrum` (writes nothing, prints a table); with `--pattern`
//! also the Jacobian's sparsity pattern at each point, the entries of the stiff method's
//! sparse LU factors of `I − hγJ` (`solver::wmatrix`) and the number of column groups of its
//! grouped forward difference (`solver::fdjac`).

use electric_ship::model::{Plant, StateVec, N_STATES};
use electric_ship::scenario::paper_maneuver_observed;
use electric_ship::solver::rkm::{MERSON_A, MERSON_B};
use electric_ship::solver::fdjac::column_groups;
use electric_ship::solver::rosenbrock::jacobian_fd;
use electric_ship::solver::wmatrix::Sparse;
use electric_ship::solver::{Method, Rkm, System, Tolerances};
use nalgebra::SMatrix;

/// Relative times T at which the spectrum is shown.
const POINTS: [f64; 6] = [1.0, 10.0, 15.5, 20.0, 30.0, 39.9];

/// Merson's stability function R(z) = 1 + Σ b_i k_i with k_i = z (1 + Σ_j a_ij k_j).
fn merson_r(z: f64) -> f64 {
    let mut k = [0.0; 5];
    for i in 0..5 {
        k[i] = z * (1.0 + (0..i).map(|j| MERSON_A[i][j] * k[j]).sum::<f64>());
    }
    1.0 + (0..5).map(|i| MERSON_B[i] * k[i]).sum::<f64>()
}

/// The real-axis stability limit x > 0 of Merson's method: |R(−x)| ≤ 1 on [0, x].
fn merson_limit() -> f64 {
    let (mut lo, mut hi) = (1.0, 10.0); // |R(−1)| < 1 < |R(−10)|
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if merson_r(-mid).abs() <= 1.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// One sample: time, the five eigenvalues with the most negative real part, the last steps.
struct Sample {
    t: f64,
    fastest: Vec<(f64, f64)>,
}

/// One character per Jacobian entry: `.` zero, `-` |J| < 1e-3, `o` < 1, `O` < 10, `#` ≥ 10 (1/s).
fn print_pattern(t: f64, jac: &[[f64; N_STATES]; N_STATES]) {
    let (nj, nl, nu) = Sparse::new(jac).counts();
    let mut rows = [0u64; N_STATES];
    for (m, row) in rows.iter_mut().zip(jac) {
        for (j, v) in row.iter().enumerate() {
            if *v != 0.0 {
                *m |= 1 << j;
            }
        }
    }
    let (_, groups) = column_groups(&rows);
    println!(
        "t = {t:.1} s: {nj} non-zero entries of J; sparse LU of I − hγJ (Markowitz order): {nl} in L, {nu} in U \
         off the diagonal; {groups} column groups"
    );
    for (i, row) in jac.iter().enumerate() {
        let marks: String = row
            .iter()
            .map(|v| match v.abs() {
                0.0 => '.',
                a if a < 1e-3 => '-',
                a if a < 1.0 => 'o',
                a if a < 10.0 => 'O',
                _ => '#',
            })
            .collect();
        println!("{i:2} {marks}");
    }
}

fn spectrum(plant: &Plant, t: f64, y: &StateVec, pattern: bool) -> Result<Vec<(f64, f64)>, String> {
    let mut f0 = [0.0; N_STATES];
    plant.rhs(t, y, &mut f0)?;
    let mut jac = [[0.0; N_STATES]; N_STATES];
    let mut f_t = [0.0; N_STATES];
    let mut n = 0;
    jacobian_fd(plant, t, y, &f0, &mut jac, &mut f_t, &mut n)?;
    if pattern {
        print_pattern(t, &jac);
    }
    let m = SMatrix::<f64, N_STATES, N_STATES>::from_fn(|i, j| jac[i][j]);
    let mut ev: Vec<(f64, f64)> = m.complex_eigenvalues().iter().map(|c| (c.re, c.im)).collect();
    ev.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(ev)
}

fn run(method: Method, with_spectrum: bool, pattern: bool) -> Result<(Vec<Sample>, Vec<f64>), String> {
    let tol = Tolerances::default();
    let mut samples = Vec::new();
    let mut steps = Vec::new();
    let mut next = 0;
    let mut err = None;
    let tb = Plant::new(Default::default()).map_err(|e| e.to_string())?.bases().time();
    let observe = |t: f64, plant: &Plant, y: &StateVec, rkm: &Rkm<N_STATES>| {
        if next < POINTS.len() && t >= POINTS[next] * tb {
            next += 1;
            steps.push(rkm.stats().h_last);
            if with_spectrum {
                match spectrum(plant, t, y, pattern) {
                    Ok(ev) => samples.push(Sample { t, fastest: ev.into_iter().take(5).collect() }),
                    Err(e) => err = Some(e),
                }
            }
        }
    };
    paper_maneuver_observed(0.15, tol, 0.1, |r| r.set_method(method), observe)?;
    match err {
        Some(e) => Err(e),
        None => Ok((samples, steps)),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let pattern = args.iter().any(|a| a == "--pattern");
    if args.iter().any(|a| a != "--pattern") {
        println!("spectrum: prints the Jacobian's fastest eigenvalues (1/s) at T = {POINTS:?} of the paper's maneuver,");
        println!("Merson's stability-limited step for them and the steps RKM and ROS34PW2 took.");
        println!("  --pattern   also the Jacobian's sparsity pattern there (. 0, - <1e-3, o <1, O <10, # ≥10, in 1/s)");
        println!("              and the off-diagonal entries of the stiff method's sparse LU of I − hγJ, and the number");
        println!("              of column groups of its grouped forward difference");
        return;
    }
    let x = merson_limit();
    let result = run(Method::Rkm, true, pattern).and_then(|(s, h_rkm)| run(Method::Rosenbrock, false, false).map(|(_, h_ros)| (s, h_rkm, h_ros)));
    let (samples, h_rkm, h_ros) = match result {
        Ok(r) => r,
        Err(e) => {
            eprintln!("spectrum: {e}");
            std::process::exit(1);
        }
    };
    println!("Merson's real-axis stability limit: h·|λ| ≤ {x:.4} (from its stability function)");
    println!("| t (s) | fastest eigenvalues λ (1/s) | Merson limit {x:.3}/|λ₁| (s) | RKM step (s) | ROS34PW2 step (s) |");
    println!("|---|---|---|---|---|");
    for (k, s) in samples.iter().enumerate() {
        let ev: Vec<String> = s.fastest.iter().map(|(re, im)| if im.abs() > 1e-9 { format!("{re:.2}{im:+.2}i") } else { format!("{re:.2}") }).collect();
        let h_lim = x / s.fastest.first().map_or(f64::NAN, |e| e.0.hypot(e.1));
        println!("| {:.1} | {} | {:.4} | {:.4} | {:.4} |", s.t, ev.join(", "), h_lim, h_rkm[k], h_ros.get(k).copied().unwrap_or(f64::NAN));
    }
}
