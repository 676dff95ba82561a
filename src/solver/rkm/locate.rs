//! Event location inside an accepted Runge–Kutta–Merson step (docs/model.md §16): the
//! bisection of [`Rkm::locate_event`], moved out of `rkm.rs` as it was.

use super::*;

impl<const N: usize> Rkm<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// Bisection on the step size for the first sign change of the event functions in a
    /// step of size `h` from `(t0, y0)` (k1 in `k[0]`, the full step's result in `y1`, its
    /// event values in `g_hi`). Returns the right end `hi` of the final bracket, with the
    /// state there in `y_event` and the event values there in `g_hi`. The error test is not
    /// repeated for the shorter steps (their error is below that of the accepted full step
    /// to leading order); a shorter step with a non-finite value ends the bisection.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn locate_event<S: System<N>>(
        &mut self,
        sys: &S,
        t0: f64,
        y0: &[f64; N],
        h: f64,
        g0: &[f64],
        g_hi: &mut [f64],
        st: &mut Stats,
    ) -> Result<f64, SolverError> {
        let ne = g0.len();
        let mut g_mid = [0.0; MAX_EVENTS];
        self.y_event = self.y1;
        let width = self.tol.h_min.max(1e-9 * t0.abs().max((t0 + h).abs()) + 1e-12);
        let (mut lo, mut hi) = (0.0, h);
        for _ in 0..MAX_BISECTIONS {
            if hi - lo < width {
                break;
            }
            let mid = 0.5 * (lo + hi);
            match self.step(sys, t0, y0, mid, &mut st.n_rhs)? {
                Trial::NonFinite(_) => break,
                Trial::Done(_) => {
                    sys.events(t0 + mid, &self.y1, &mut g_mid[..ne]);
                    if any_crossing(g0, &g_mid[..ne]) {
                        hi = mid;
                        self.y_event = self.y1;
                        g_hi.copy_from_slice(&g_mid[..ne]);
                    } else {
                        lo = mid;
                    }
                }
            }
        }
        Ok(hi)
    }
}
