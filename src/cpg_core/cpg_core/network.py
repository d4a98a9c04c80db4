"""Network of amplitude-controlled phase oscillators (paper eqs. 1-3), single or batched.

For oscillators i = 0..N-1::

    dtheta_i/dt = w_i + sum_j lambda_ij sin(theta_j - theta_i - dphi_ij)          (1)
    d2r_i/dt2   = mu_i^2 (R_i - r_i) - damping * mu_i * dr_i/dt                    (2)
    x_i         = r_i (1 + sin theta_i)                                            (3)

Eq. (2) is second order (the paper prints a first derivative, which cannot be right by units); ``damping`` is
the paper's 3/2 by default (damping ratio 0.75, 2.8 % overshoot); 2 is critical damping (Ijspeert 2007).

State layout: one float array ``y`` of shape (3, B, N) = (theta, r, dr/dt), each (B, N) block contiguous, so
the same kernel advances one network (B = 1) or B independent networks sharing the parameters, and every
elementwise operation runs as one flat loop. The coupling sum is one small complex matrix product per stage:
with z = exp(i theta) and K_ij = lambda_ij exp(-i dphi_ij),

    sum_j lambda_ij sin(theta_j - theta_i - dphi_ij) = Im(conj(z_i) (z K^T)_i)
                                                     = Re(z_i) Im((zK^T)_i) - Im(z_i) Re((zK^T)_i).

The frequency rides along on the diagonal: adding i w_i to K_ii adds Im(conj(z_i) i w_i z_i) = w_i |z_i|^2 = w_i
(to rounding), so the whole right-hand side of eq. (1) is that one product.

Parameters are validated when set; `derivatives_into` and `step` check nothing and write into scratch
allocated at construction. Phases are wrapped to [0, 2 pi) after every step, so they stay bounded over any run
length.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from .errors import CpgConfigError, finite, integer
from .integrators import ButcherTableau, RungeKuttaStepper, get_method

TWO_PI = 2.0 * math.pi   # one cycle of an oscillator phase, rad: the one definition in the workspace
PAPER_DAMPING = 1.5


def _vector(name: str, value: Any, n: int, *, minimum: float | None = None, strict: bool = False) -> np.ndarray:
    """A finite float vector of length n (a scalar is broadcast), optionally bounded below."""
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise CpgConfigError(name, value, f"a finite number or a sequence of {n} finite numbers") from None
    if arr.ndim == 0:
        arr = np.full(n, float(arr))
    if arr.shape != (n,):
        raise CpgConfigError(name, value, f"a scalar or a sequence of length {n} (got shape {arr.shape})")
    if not np.all(np.isfinite(arr)):
        raise CpgConfigError(name, value, "finite numbers (no NaN or inf)")
    if minimum is not None:
        bad = arr <= minimum if strict else arr < minimum
        if np.any(bad):
            rel = ">" if strict else ">="
            raise CpgConfigError(name, value, f"every value {rel} {minimum}")
    return arr


def _matrix(name: str, value: Any, n: int, *, minimum: float | None = None) -> np.ndarray:
    """A finite N x N float matrix (a scalar is broadcast to every off-diagonal entry)."""
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise CpgConfigError(name, value, f"a finite {n} x {n} matrix") from None
    if arr.ndim == 0:
        arr = np.full((n, n), float(arr))
        np.fill_diagonal(arr, 0.0)
    if arr.shape != (n, n):
        raise CpgConfigError(name, f"array of shape {arr.shape}", f"a {n} x {n} matrix")
    if not np.all(np.isfinite(arr)):
        raise CpgConfigError(name, value, "finite numbers (no NaN or inf)")
    if minimum is not None and np.any(arr < minimum):
        raise CpgConfigError(name, value, f"every entry >= {minimum}")
    return arr


def check_dt(dt: Any, maximum: float | None = None) -> float:
    """Validate a time step: a finite positive number (at most ``maximum`` if given)."""
    limit = f" and <= {maximum}" if maximum is not None else ""
    return finite("dt", dt, 0.0, math.inf if maximum is None else maximum,
                  f"a finite number of seconds > 0{limit}", lo_open=True)


class OscillatorNetwork:
    """N coupled amplitude-controlled phase oscillators (eqs. 1-3); ``batch`` independent copies if given.

    Parameters
    ----------
    omega : (N,) or scalar, rad/s       intrinsic frequency w_i
    coupling : (N, N) or scalar         lambda_ij >= 0 (row i is what oscillator i receives); a scalar couples all
    phase_offsets : (N, N)              dphi_ij, rad (lock: theta_j - theta_i = dphi_ij)
    amplitude : (N,) or scalar          R_i >= 0
    mu : (N,) or scalar                 mu_i > 0, 1/s
    damping : (N,) or scalar            factor of mu_i dr_i/dt in eq. (2), >= 0 (paper 1.5, critical 2)
    method : 'rk4' (default), 'euler', 'midpoint' or a ButcherTableau
    batch : None for one network (state arrays of shape (N,)), or B for B networks (state (B, N))
    theta0, r0, rdot0 : initial state, shape (N,) or (B, N); default theta 0, r = R, dr/dt = 0
    n : number of oscillators, if omega, phase_offsets and coupling are all scalars

    After construction the arrays ``omega``, ``coupling``, ... are the validated parameters; change them with
    the ``set_*`` methods (which validate and refresh the kernel's derived terms), not in place.
    """

    def __init__(self, omega: Any, coupling: Any, phase_offsets: Any, amplitude: Any = 1.0, mu: Any = 1.0,
                 damping: Any = PAPER_DAMPING, *, method: str | ButcherTableau = "rk4", batch: int | None = None,
                 theta0: Any = None, r0: Any = None, rdot0: Any = None, n: int | None = None) -> None:
        if n is None:   # the size of the first non-scalar of omega, phase_offsets, coupling
            shapes = [np.shape(v) for v in (omega, phase_offsets, coupling) if np.ndim(v) > 0]
            if not shapes:
                raise CpgConfigError("number of oscillators", None,
                                     "n, or omega / phase_offsets / coupling given as arrays")
            n = int(shapes[0][0])
        n = integer("number of oscillators", n, 1)
        if batch is not None:
            batch = integer("batch", batch, 1, allowed="None or an integer >= 1")
        self.n = n
        self.batched = batch is not None
        self.batch_size = int(batch) if batch is not None else 1
        b = self.batch_size
        self.y = np.zeros((3, b, n))
        self.t = 0.0
        # Parameters (validated setters fill these).
        self.omega = np.zeros(n)
        self.amplitude = np.zeros(n)
        self.mu = np.ones(n)
        self.damping = np.zeros(n)
        self.coupling = np.zeros((n, n))
        self.phase_offsets = np.zeros((n, n))
        self._kt = np.zeros((n, n), dtype=complex)     # K^T, K_ij = lambda_ij exp(-i dphi_ij) + i w_i [i = j]
        self._kt_coupling_diag = np.zeros(n, dtype=complex)
        self._mu2 = np.zeros(n)                        # mu^2
        self._mu2_r = np.zeros(n)                      # mu^2 R
        self._dmu = np.zeros(n)                        # damping mu
        self._amp_coef = np.zeros((2, 1, n))           # (-mu^2, -damping mu)
        self._active = np.ones((3, 1, n))              # 0 where an oscillator is held
        self._any_held = False
        # Kernel scratch.
        self._z = np.zeros((b, n), dtype=complex)
        self._kz = np.zeros((b, n), dtype=complex)
        self._tmp = np.zeros((b, n))
        self._amp_tmp = np.zeros((2, b, n))
        self._out = np.zeros((3, b, n))
        self.set_method(method)
        self.set_omega(omega)
        self.set_amplitude(amplitude)
        self.set_mu(mu)
        self.set_damping(damping)
        self.set_coupling(coupling, phase_offsets)
        self.set_state(theta0, r0, rdot0)

    # ---- parameters (validated once, here) --------------------------------------------------------------
    def set_method(self, method: str | ButcherTableau) -> None:
        self.method = get_method(method)
        self._stepper = RungeKuttaStepper(self.method, self.y.shape)
        self._theta_all = self.y[0]
        self._cache_views()

    def set_omega(self, omega: Any) -> None:
        self.set_omega_unchecked(_vector("omega", omega, self.n))

    def set_omega_unchecked(self, omega: Any) -> None:
        """Set w (a float or (N,) array of finite values) without validation: for callers that validated it."""
        self.omega[:] = omega
        self._kt.flat[:: self.n + 1] = self._kt_coupling_diag + 1j * self.omega
        self._k1_valid = False

    def set_amplitude(self, amplitude: Any) -> None:
        """Target amplitudes R_i (>= 0); r_i follows eq. (2)."""
        self.amplitude[:] = _vector("amplitude R", amplitude, self.n, minimum=0.0)
        self._update_amplitude_terms()

    def set_mu(self, mu: Any) -> None:
        self.mu[:] = _vector("mu", mu, self.n, minimum=0.0, strict=True)
        self._update_amplitude_terms()

    def set_damping(self, damping: Any) -> None:
        self.damping[:] = _vector("damping", damping, self.n, minimum=0.0)
        self._update_amplitude_terms()

    def set_coupling(self, coupling: Any = None, phase_offsets: Any = None) -> None:
        """Coupling strengths lambda_ij (>= 0) and/or phase offsets dphi_ij (rad), both N x N."""
        lam = self.coupling if coupling is None else _matrix("coupling lambda", coupling, self.n, minimum=0.0)
        dphi = self.phase_offsets if phase_offsets is None else _matrix("phase offsets dphi", phase_offsets, self.n)
        self.coupling[:] = lam
        self.phase_offsets[:] = dphi
        self._update_coupling_terms()

    def set_phase_offsets_unchecked(self, phase_offsets: np.ndarray) -> None:
        """Set dphi (N x N, finite) without validation: for callers that validated the path (transitions)."""
        self.phase_offsets[:] = phase_offsets
        self._update_coupling_terms()

    def _update_coupling_terms(self) -> None:
        self._kt[:] = (self.coupling * np.exp(-1j * self.phase_offsets)).T
        self._kt_coupling_diag[:] = np.diagonal(self._kt)
        self._kt.flat[:: self.n + 1] += 1j * self.omega
        self._k1_valid = False

    def _update_amplitude_terms(self) -> None:
        np.multiply(self.mu, self.mu, out=self._mu2)
        np.multiply(self._mu2, self.amplitude, out=self._mu2_r)
        np.multiply(self.damping, self.mu, out=self._dmu)
        self._amp_coef[0, 0] = -self._mu2
        self._amp_coef[1, 0] = -self._dmu
        self._k1_valid = False

    def set_state(self, theta: Any = None, r: Any = None, rdot: Any = None) -> None:
        """Set the state; each of theta, r, dr/dt is (N,) or (B, N) (broadcast over the batch); None = default."""
        n, shape = self.n, (self.batch_size, self.n)

        def arr(name: str, value: Any, default: np.ndarray) -> np.ndarray:
            if value is None:
                return np.broadcast_to(default, shape)
            a = np.array(value, dtype=float)
            try:
                a = np.broadcast_to(a, shape)
            except ValueError:
                raise CpgConfigError(name, f"array of shape {a.shape}", f"shape ({n},) or {shape}") from None
            if not np.all(np.isfinite(a)):
                raise CpgConfigError(name, value, "finite numbers")
            return a

        th = arr("theta", theta, np.zeros(n))
        rr = arr("r", r, self.amplitude)
        rd = arr("rdot", rdot, np.zeros(n))
        self.y[0] = np.mod(th, TWO_PI)
        self.y[1] = rr
        self.y[2] = rd
        self._k1_valid = False

    def hold(self, mask: Any) -> None:
        """Freeze the state of the oscillators where ``mask`` is true (paper Fig. 5); all-false releases."""
        m = np.asarray(mask, dtype=bool)
        if m.shape != (self.n,):
            raise CpgConfigError("hold mask", mask, f"a boolean sequence of length {self.n}")
        self._active[:] = (~m).astype(float)
        self._any_held = bool(m.any())
        self._k1_valid = False

    @property
    def held(self) -> np.ndarray:
        return self._active[0, 0] == 0.0

    # ---- state views ----------------------------------------------------------------------------------
    def _view(self, k: int) -> np.ndarray:
        v = self.y[k]
        return v if self.batched else v[0]

    @property
    def theta(self) -> np.ndarray:
        """Phases in [0, 2 pi), shape (N,) or (B, N) (a view: copy before keeping)."""
        return self._view(0)

    @property
    def r(self) -> np.ndarray:
        return self._view(1)

    @property
    def rdot(self) -> np.ndarray:
        return self._view(2)

    def output(self) -> np.ndarray:
        """Eq. (3): x = r (1 + sin theta)."""
        return self.r * (1.0 + np.sin(self.theta))

    # ---- kernel ----------------------------------------------------------------------------------------
    @staticmethod
    def _split(a: np.ndarray) -> tuple[np.ndarray, ...]:
        """theta, r, dr/dt and the (r, dr/dt) pair of a stacked (3, B, N) array, as views."""
        return a[0], a[1], a[2], a[1:]

    def _cache_views(self) -> None:
        """Pre-split views of every buffer the stepper calls the kernel with (indexing costs like a ufunc)."""
        self._views = {id(a): self._split(a) for a in (self.y, self._out) + self._stepper.stage_buffers}
        self._amp_tmp0, self._amp_tmp1 = self._amp_tmp
        self._z_parts = self._z.real, self._z.imag
        self._kz_parts = self._kz.real, self._kz.imag
        self._k1_valid = False

    def invalidate(self) -> None:
        """Forget the cached f(y): call after changing parameters or the state directly."""
        self._k1_valid = False

    def derivatives_into(self, y: np.ndarray, out: np.ndarray) -> None:
        """Write d/dt of the stacked state ``y`` (3, B, N) into ``out`` (3, B, N). No checks, no allocation."""
        views = self._views
        theta, r, rdot, amp_state = views.get(id(y)) or self._split(y)
        dtheta, dr, drdot, _ = views.get(id(out)) or self._split(out)
        zr, zi = self._z_parts
        kzr, kzi = self._kz_parts
        tmp = self._tmp
        # eq. (1): Im(conj(z) (z K^T))
        np.cos(theta, out=zr)
        np.sin(theta, out=zi)
        np.matmul(self._z, self._kt, out=self._kz)
        np.multiply(zr, kzi, out=dtheta)
        np.multiply(zi, kzr, out=tmp)
        np.subtract(dtheta, tmp, out=dtheta)             # w_i + coupling (w sits on K's diagonal)
        # eq. (2) as two first-order equations: r' = rdot, rdot' = mu^2 R - mu^2 r - damping mu rdot
        np.copyto(dr, rdot)
        np.multiply(amp_state, self._amp_coef, out=self._amp_tmp)   # (-mu^2 r, -damping mu rdot)
        np.add(self._amp_tmp0, self._amp_tmp1, out=drdot)
        np.add(drdot, self._mu2_r, out=drdot)
        if self._any_held:
            np.multiply(out, self._active, out=out)

    def state_derivative(self) -> np.ndarray:
        """f(y) at the current state, (3, B, N) = (dtheta/dt, dr/dt, d2r/dt2); cached for the next step's k1.

        A view into scratch: read it before the next step.
        """
        k1 = self._stepper.first_stage
        if not self._k1_valid:
            self.derivatives_into(self.y, k1)
            self._k1_valid = True
        return k1

    def derivatives(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(dtheta/dt, dr/dt, d2r/dt2) at the current state, shapes like `theta`."""
        self.derivatives_into(self.y, self._out)
        o = self._out.copy()
        return tuple(p if self.batched else p[0] for p in o)  # type: ignore[return-value]

    def step(self, dt: float) -> None:
        """Advance by dt seconds (one step of the method; dt may change from call to call). dt is not checked."""
        self._stepper.step(self.derivatives_into, self.y, dt, self._k1_valid)
        self._k1_valid = False
        np.remainder(self._theta_all, TWO_PI, out=self._theta_all)
        self.t += dt

    def run(self, duration: float, dt: float) -> None:
        """Advance by ``duration`` seconds in steps of at most ``dt`` (validated)."""
        dt = check_dt(dt)
        duration = finite("duration", duration, 0.0, allowed="a finite number of seconds >= 0")
        if duration == 0:
            return
        steps = max(1, int(math.ceil(duration / dt - 1e-9)))
        h = duration / steps
        for _ in range(steps):
            self.step(h)


def pattern_offsets(pattern: np.ndarray) -> np.ndarray:
    """The dphi matrix that locks ``theta_i - theta_0 = pattern_i``: dphi_ij = pattern_j - pattern_i."""
    p = np.asarray(pattern, dtype=float)
    return p[None, :] - p[:, None]


def wrap_pi(x: Any) -> Any:
    """Wrap angles to [-pi, pi)."""
    return np.mod(np.asarray(x) + math.pi, TWO_PI) - math.pi


def pattern_error(theta: np.ndarray, pattern: np.ndarray) -> np.ndarray:
    """Worst pairwise phase error max_ij |wrap((theta_j - theta_i) - (pattern_j - pattern_i))|, per network.

    ``theta`` is (N,) or (B, N); returns a float or a (B,) array.
    """
    th = np.asarray(theta, dtype=float)
    u = th - np.asarray(pattern, dtype=float)          # equal for all i at lock
    pair = wrap_pi(u[..., None, :] - u[..., :, None])
    return np.max(np.abs(pair), axis=(-2, -1))
