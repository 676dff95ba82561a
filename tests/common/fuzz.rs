//! The harness shared by the property tests of the C API (tests/fuzz_c_api.rs for FMI 2.0
//! Co-Simulation, tests/fuzz_me.rs for FMI 2.0 Model Exchange, tests/fuzz_c_api_fmi3.rs for
//! FMI 3.0): the seeded generator, the hostile numbers, the cases and seed from the
//! environment, the guard that names a failing case, and the tally of calls by function and
//! status with its checks. `fmi2Status` and `fmi3Status` are both a C `int` with the same
//! codes (0 OK … 4 Fatal), so one status type serves both standards.

use std::collections::BTreeMap;
use std::ffi::c_int;

/// SplitMix64: a small, seeded generator.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    pub fn chance(&mut self, p: f64) -> bool {
        ((self.next() >> 11) as f64 / (1u64 << 53) as f64) < p
    }
    pub fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())]
    }
}

/// A hostile number (non-finite, huge, zero, negative, subnormal) or an ordinary one.
pub fn hostile(rng: &mut Rng) -> f64 {
    rng.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300, -1e300, 0.0, -1.0, 1.0, 0.3, 5e-324, 1e6])
}

/// An address no FMU state handle has: for the calls with a junk handle.
pub fn junk_address(rng: &mut Rng) -> usize {
    rng.pick(&[0xdead_beef_usize, 8, usize::MAX, 0x10_0000 | 0b110])
}

/// `(cases, seed)` from `FUZZ_CASES` (else `default_cases`) and `FUZZ_SEED` (else 1).
pub fn cases_and_seed(default_cases: u64) -> (u64, u64) {
    let var = |name: &str| std::env::var(name).ok().and_then(|s| s.parse().ok());
    (var("FUZZ_CASES").unwrap_or(default_cases), var("FUZZ_SEED").unwrap_or(1))
}

/// The generator's seed of case `case` of run `seed`.
pub fn case_seed(seed: u64, case: u64) -> u64 {
    seed.wrapping_mul(1_000_003).wrapping_add(case)
}

/// Held during a case: if the case panics, says which case of which seed and how to rerun it.
pub struct CaseGuard {
    pub label: &'static str,
    pub seed: u64,
    pub case: u64,
}

impl Drop for CaseGuard {
    fn drop(&mut self) {
        if std::thread::panicking() {
            let (label, seed, case) = (self.label, self.seed, self.case);
            eprintln!("{label}: failed in case {case} of seed {seed} (rerun: FUZZ_SEED={seed} FUZZ_CASES={})", case + 1);
        }
    }
}

/// Calls by (function, status).
pub type Tally = BTreeMap<(String, c_int), u64>;

/// Counts status `st` of function `f` and checks that it is a status of the standard
/// (`prefix` "fmi2" or "fmi3") and not Fatal.
pub fn count_status(tally: &mut Tally, prefix: &str, f: &str, st: c_int) {
    *tally.entry((f.to_string(), st)).or_default() += 1;
    assert!((0..=4).contains(&st), "{f}: status {st} is not an {prefix}Status");
    assert_ne!(st, 4, "{f} returned {prefix}Fatal");
}

/// Adds the counts of `from` to `into`.
pub fn add_tally(into: &mut Tally, from: &Tally) {
    for (k, n) in from {
        *into.entry(k.clone()).or_default() += n;
    }
}

/// Checks that every (function, status) of `wanted` occurred: the sequences reached what
/// they are meant to test.
pub fn assert_reached(tally: &Tally, wanted: &[(&str, c_int)]) {
    for &(f, st) in wanted {
        assert!(tally.get(&(f.to_string(), st)).copied().unwrap_or(0) > 0, "no {f} with status {st}: {tally:?}");
    }
}
