//! Prints the suction curves of the example vessel's bow thruster as CSV on stdout: the
//! paper's Fig. 3 (resulting side force and moment against speed and against m) and Fig. 4
//! (suction point against m), evaluated by `thruster::forces`, the function the FMU calls, at
//! full pitch, rated propeller speed and straight course (no sway, no yaw).
//!
//! Usage: `cargo run --bin suction-curves [--momentum|--p10] [--m-rec M] [--v-max KN]`
//! Columns: v_kn (ship speed, kn), m (1), T0 (side force / T_Th), M0 (moment / (T_Th h_h)),
//! M0_p20 (the paper's direct fit (20) at the same m), h_c (suction point, fraction of L
//! forward of G), v_s (jet speed, m/s). Writes nothing but stdout.

use electric_ship::model::hydro::suction;
use electric_ship::model::hydro::thruster::{self, Params};
use electric_ship::units::Bases;

const HELP: &str = "suction-curves: CSV of the bow thruster's suction ratios against speed (stdout)

Usage: cargo run --bin suction-curves -- [--momentum | --p10] [--m-rec M] [--v-max KN] [--steps N]
  --momentum   jet speed v_s = sqrt(T_Th/(rho A_0)) (the default of the FMU)
  --p10        jet speed v_s = lambda_s n D of the paper's (10)
  --m-rec M    speed ratio at which the suction has vanished (default 1.5)
  --v-max KN   largest ship speed, knots (default 16)
  --steps N    number of speed intervals (default 320)
Columns: v_kn, m, T0, M0, M0_p20, h_c, v_s (kn, 1, 1, 1, 1, fraction of L, m/s)";

struct Options {
    momentum: bool,
    m_rec: f64,
    v_max_kn: f64,
    steps: usize,
}

fn parse(args: &[String]) -> Result<Option<Options>, String> {
    let mut o = Options { momentum: true, m_rec: suction::M_REC_DEFAULT, v_max_kn: 16.0, steps: 320 };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| -> Result<f64, String> {
            let v = it.next().ok_or(format!("{name} needs a value"))?;
            v.parse::<f64>().map_err(|_| format!("{name}: not a number: {v}"))
        };
        match a.as_str() {
            "-h" | "--help" => return Ok(None),
            "--momentum" => o.momentum = true,
            "--p10" => o.momentum = false,
            "--m-rec" => o.m_rec = value("--m-rec")?,
            "--v-max" => o.v_max_kn = value("--v-max")?,
            "--steps" => o.steps = value("--steps")? as usize,
            other => return Err(format!("unknown argument {other} (see --help)")),
        }
    }
    if !(o.v_max_kn > 0.0 && o.v_max_kn.is_finite()) || o.steps == 0 || o.steps > 100_000 {
        return Err("--v-max must be > 0 and --steps in 1..=100000".into());
    }
    Ok(Some(o))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let o = match parse(&args) {
        Ok(Some(o)) => o,
        Ok(None) => {
            println!("{HELP}");
            return;
        }
        Err(e) => {
            eprintln!("suction-curves: {e}");
            std::process::exit(2);
        }
    };
    let p = Params { momentum_vs: o.momentum, m_rec: o.m_rec, ..Params::bow() };
    if let Err(e) = p.validate() {
        eprintln!("suction-curves: {e}");
        std::process::exit(2);
    }
    let bases = Bases { length: 65.1, speed: 13.0 * 1852.0 / 3600.0, force: 290.0e3 };
    println!("v_kn,m,T0,M0,M0_p20,h_c,v_s");
    for i in 0..=o.steps {
        let v_kn = o.v_max_kn * i as f64 / o.steps as f64;
        let f = thruster::forces(&p, &bases, p.pd_max, p.n0, v_kn * 1852.0 / 3600.0, 0.0);
        let t0 = f.side_force_n / f.t_th_n;
        let m0 = f.yaw_moment_nm / (f.t_th_n * p.x_h * bases.length);
        let p20 = suction::m0_rel_p20(f.m);
        println!("{v_kn:.4},{:.6},{t0:.6},{m0:.6},{p20:.6},{:.6},{:.6}", f.m, f.h_c, f.v_s);
    }
}
