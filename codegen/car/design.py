"""The full car's body loop, designed from its linear model (models.car.linear_matrices),
its baselines and its stability gate.

Modal LQ, the way Section 3.1 designs the quarter car's: an ideal force at each
corner, the LQ of Eq. (5) written for the car,

    J = int sum_i [(x_r - x_w)_i^2 + r1 (x_w - x_c)_i^2 + r3 F_i^2]
            + r2 (w_heave z''^2 + w_pitch theta''^2 + w_roll phi''^2) dt,

with r1, r2, r3 the quarter car's ([mainloop]) and the ride weighted per mode as the
sum of the quarter car's term over the corners would weigh it with the CG in the
middle: w_heave = 4 ride_heave, w_pitch = ride_pitch sum x_i^2, w_roll = ride_roll
sum y_i^2 ([vehicle] ride_* = 1: the corners' sum).  The input is the modal command u
(heave force, pitch and roll moments) and F = D u (models.car.distribution), so that
the corner forces' cost is r3 u' D'D u.  With a body of four point masses at the
corners this is the quarter car's design once per mode (the anchor: the heave mode's
gain is the quarter car's K).

Skyhook (a baseline, not in the paper): u_j = -c_j v_j with c_j = 2 zeta_sky
sqrt(k_j I_j), k_j the mode's suspension stiffness (sum k_s, sum k_s x_i^2,
sum k_s y_i^2) and I_j its inertia (M, I_pitch, I_roll).

Passive and LQ-ideal: the linear car with each corner's damping raised to zeta_passive
(baselines.passive_c_s on the corner's static load), and with an ideal first-order
force loop of f_ideal per corner under the modal LQ.

The gate (refuses with a ConfigError naming the key):
  * each body law in use stabilises the linear car with ideal forces (continuous);
  * the combined sampled loop: the plant held over the force loops' T, each corner's
    force following its command filter (Eq. 18, ZOH, a_f of the law's section: the
    ARC/MARC loop tracks F_df), the body loop sampled every n = T_body / T force
    samples and held in between; the monodromy matrix over one body period has
    spectral radius < 1;
  * each corner's rig (its overrides) passes sample_check's RK4 bounds.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from .. import sample_check
from ..config import Config, ConfigError, override
from ..linear import LinearSystem
from ..mainloop import baselines, checks
from ..mainloop.checks import DesignError
from ..models import car
from . import vehicle

N_STATE = 4 * len(car.CORNER_STATE) + len(car.BODY)
BODY_INDEX = tuple(range(4 * len(car.CORNER_STATE), N_STATE))


def nominal_corners(cfg: Config, c_s: list | None = None) -> list[dict]:
    """The corners the controllers are designed for: the [suspension] values at each."""
    p = {k: float(cfg["suspension"][k]) for k in vehicle.SUSPENSION}
    return [p | ({"c_s": c_s[i]} if c_s else {}) for i in range(4)]


def linear_model(cfg: Config, c_s: list | None = None) -> dict[str, np.ndarray]:
    return car.linear_matrices(nominal_corners(cfg, c_s), vehicle.geometry(cfg))


def ride_weights(cfg: Config) -> np.ndarray:
    """(w_heave, w_pitch, w_roll): the modal ride weights of J, as factors of r2."""
    v = cfg["vehicle"]
    xs, ys = car.lever_arms(vehicle.geometry(cfg))
    return np.array([4.0 * v["ride_heave"], v["ride_pitch"] * sum(x * x for x in xs),
                     v["ride_roll"] * sum(y * y for y in ys)])


def cost_matrices(cfg: Config, lin, D) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Q, R, N) of J on the state X and the modal command u (F = D u)."""
    m = cfg["mainloop"]
    rows = [lin["C_tyre"], lin["C_stroke"], lin["C_acc_z"], lin["C_acc_pitch"], lin["C_acc_roll"]]
    frows = [lin["D_tyre"], lin["D_stroke"], lin["D_acc_z"], lin["D_acc_pitch"], lin["D_acc_roll"]]
    Cz = np.vstack(rows)
    Dz = np.vstack(frows) @ D
    W = np.diag(np.concatenate([np.ones(4), np.full(4, float(m["r1"])), float(m["r2"]) * ride_weights(cfg)]))
    checks.symmetric_psd("car LQ weights W of J", W)
    Q = Cz.T @ W @ Cz
    N = Cz.T @ W @ Dz
    R = Dz.T @ W @ Dz + float(m["r3"]) * (D.T @ D)
    return Q, R, N


NEWTON_STEPS = 3


def lq_gain(A, B, Q, R, N) -> np.ndarray:
    """K of J = int X'QX + 2X'Nu + u'Ru with lq.gain's checks (the quarter car's), from
    scipy's Riccati solution.  Not refined at 50 digits as the quarter car's (precise.py:
    a 225 x 225 system per Newton step at 15 states); the car is not in the committed
    output, and the C is bit-exact against CasADi whatever the gains' last bits."""
    checks.symmetric_pd("car LQ R (the weight on the modal command)", R)
    Rinv_Nt = np.linalg.solve(R, N.T)
    Q_ = Q - N @ Rinv_Nt
    checks.symmetric_psd("car LQ Q (less its cross term N R^-1 N')", Q_)
    checks.stabilisable("car LQ pair (A, B D)", A, B)
    try:
        P = scipy.linalg.solve_continuous_are(A, B, Q, R, s=N)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise DesignError(f"car LQ Riccati equation: no stabilising solution ({exc})") from None
    # Newton-Kleinman steps from scipy's solution (precise.py's iteration, in double):
    # each a Lyapunov equation; they take the gains from ~1e-7 to ~1e-12 relative.
    Ab, Qb = A - B @ Rinv_Nt, Q_
    for _ in range(NEWTON_STEPS):
        K = np.linalg.solve(R, B.T @ P)
        Acl = Ab - B @ K
        P = scipy.linalg.solve_continuous_lyapunov(Acl.T, -(Qb + K.T @ R @ K))
        P = (P + P.T) / 2
    return np.linalg.solve(R, B.T @ P + N.T)


def skyhook_gains(cfg: Config) -> np.ndarray:
    """(c_heave, c_pitch, c_roll) of the modal skyhook."""
    g = vehicle.geometry(cfg)
    xs, ys = car.lever_arms(g)
    k = float(cfg["suspension"]["k_s"])
    stiff = (4 * k, k * sum(x * x for x in xs), k * sum(y * y for y in ys))
    inert = (g["M"], g["I_pitch"], g["I_roll"])
    z = float(cfg["vehicle"]["zeta_sky"])
    return np.array([2 * z * math.sqrt(s * i) for s, i in zip(stiff, inert)])


def body_selector() -> np.ndarray:
    """S (3 x 15): the body velocities (v_z, w_pitch, w_roll) of the design state."""
    S = np.zeros((3, N_STATE))
    for j, i in enumerate(BODY_INDEX):
        S[j, i] = 1.0
    return S


@dataclass(frozen=True)
class CarDesign:
    lin: dict            # the linear car at the nominal corners (models.car.linear_matrices)
    D: np.ndarray        # (4, 3) distribution F = D u
    K: np.ndarray        # (3, 15) modal LQ, u = -K X
    sky: np.ndarray      # (3,) skyhook, u = -sky * (v_z, w_pitch, w_roll)
    Q: np.ndarray
    R: np.ndarray
    N: np.ndarray
    n_body: int          # force-loop samples per body sample
    modal: dict = None   # modal_part: the body modes' subsystem (what the gate judges)

    def feedback(self, main: str) -> np.ndarray:
        """The body law as u = -Kb X (3 x 15): LQ, or skyhook on the body velocities."""
        return self.K if main == "lq" else np.diag(self.sky) @ body_selector()


def modal_transform(g) -> np.ndarray:
    """T (15 x 15), z = T X: for each corner state (tyre, v_w, stroke) its heave, pitch
    and roll coordinates alpha = (G G')^-1 G q, then the body velocities, then the warp
    coordinates beta = w' q (w: the unit vector with G w = 0).  With identical corners
    the warp subspace is invariant and the cost does not couple it (q = G' alpha + w beta
    splits |q|^2), so the car is the body modes (12 states, what u moves) and a passive
    warp (3 states: its wheel hop, and a neutral mode: a static twist on a twisted road,
    which no modal command can change)."""
    Gm = car.generalised(g)
    Pm = np.linalg.solve(Gm @ Gm.T, Gm)
    w = scipy.linalg.null_space(Gm)[:, 0]
    ns = len(car.CORNER_STATE)
    T = np.zeros((N_STATE, N_STATE))
    for s in range(ns):
        cols = [i * ns + s for i in range(4)]
        T[3 * s:3 * s + 3, cols] = Pm
        T[N_MODAL + s, cols] = w
    for j, i in enumerate(BODY_INDEX):
        T[3 * ns + j, i] = 1.0
    return T


N_MODAL = 3 * len(car.CORNER_STATE) + len(car.BODY)     # 12: the body modes' states


def modal_part(lin, D, g) -> dict:
    """The body modes' subsystem in z = T X: A_m (12 x 12), B_m (12 x 3, input u), T."""
    T = modal_transform(g)
    Ti = np.linalg.inv(T)
    A = T @ lin["A"] @ Ti
    B = T @ lin["B"] @ D
    m = N_MODAL
    scale = np.max(np.abs(A))
    cross = max(np.max(np.abs(A[m:, :m])), np.max(np.abs(A[:m, m:])), np.max(np.abs(B[m:])))
    if cross > 1e-9 * scale:       # structural for identical design corners
        raise DesignError(f"car design: the body modes and the warp are coupled ({cross:.3g})")
    return {"A": A[:m, :m], "B": B[:m], "A_warp": A[m:, m:], "T": T, "Ti": Ti}


def compute(cfg: Config) -> CarDesign:
    g = vehicle.geometry(cfg)
    lin = linear_model(cfg)
    D = car.distribution(g)
    Q, R, N = cost_matrices(cfg, lin, D)
    mp = modal_part(lin, D, g)
    Ti, m = mp["Ti"], N_MODAL
    Qz, Nz = Ti.T @ Q @ Ti, Ti.T @ N
    K_m = lq_gain(mp["A"], mp["B"], Qz[:m, :m], R, Nz[:m])
    K = np.hstack([K_m, np.zeros((3, N_STATE - m))]) @ mp["T"]
    return CarDesign(lin=lin, D=D, K=K, sky=skyhook_gains(cfg), Q=Q, R=R, N=N, n_body=vehicle.divisor(cfg),
                     modal=mp)


# --- baselines (linear) ---------------------------------------------------------------
OUTPUTS = tuple(f"{c}_{s}" for c in car.CORNERS for s in ("acc_c", "tyre", "stroke", "F")) + (
    "acc_z", "acc_pitch", "acc_roll")


@dataclass(frozen=True)
class CarLinear:
    """x' = A x + G r (r: the four road velocities), y = C x + E r, outputs OUTPUTS."""
    A: np.ndarray
    G: np.ndarray
    C: np.ndarray
    E: np.ndarray
    name: str = ""

    def common_road(self) -> LinearSystem:
        """The same road under every wheel, as a single-input system."""
        one = np.ones((4, 1))
        return LinearSystem(self.A, self.G @ one, self.C, self.E @ one, OUTPUTS, self.name)

    def simulate(self, roads, T: float) -> dict[str, np.ndarray]:
        """Response from rest to the four road velocities (rows of roads, held over T):
        the sum of the four single-input responses (linear.LinearSystem.simulate)."""
        roads = np.asarray(roads, float)
        out = None
        for j in range(4):
            y = LinearSystem(self.A, self.G[:, j:j + 1], self.C, self.E[:, j:j + 1], OUTPUTS).simulate(roads[j], T)
            out = y if out is None else {k: out[k] + y[k] for k in out}
        return out


def _outputs(lin, F_of_extra: np.ndarray) -> np.ndarray:
    """C over [X, extra states] for OUTPUTS; F_of_extra (4 x n_extra): the corner forces
    as the extra states give them (none for the passive car)."""
    n = lin["A"].shape[0]

    def row(name, i):
        return np.concatenate([lin[f"C_{name}"][i], lin[f"D_{name}"][i] @ F_of_extra])
    rows = []
    for i in range(4):
        rows += [row("acc_c", i), row("tyre", i), row("stroke", i), np.concatenate([np.zeros(n), F_of_extra[i]])]
    rows += [row(name, 0) for name in ("acc_z", "acc_pitch", "acc_roll")]
    return np.vstack(rows)


def passive(cfg: Config, zeta: float | None = None) -> CarLinear:
    """The passive car: each corner's damping for the sprung-mass damping ratio zeta
    (default [mainloop] zeta_passive) on the body mass it carries; F = 0."""
    zeta = cfg["mainloop"]["zeta_passive"] if zeta is None else zeta
    k = float(cfg["suspension"]["k_s"])
    c_s = [baselines.passive_c_s({"k_s": k, "m_s": vehicle.static_mass(cfg, c)}, zeta) for c in car.CORNERS]
    lin = linear_model(cfg, c_s)
    C = _outputs(lin, np.zeros((4, 0)))
    return CarLinear(lin["A"], lin["G"], C, np.zeros((C.shape[0], 4)), f"passive car (zeta={zeta})")


def lq_ideal(cfg: Config, design: CarDesign, main: str = "lq", f_ideal: float | None = None) -> CarLinear:
    """The linear car + an ideal first-order force loop per corner, F' = w (F_d - F),
    under the body law F_d = -D Kb X; state [X, F]."""
    lin = design.lin
    f = cfg["mainloop"]["f_ideal"] if f_ideal is None else f_ideal
    w = 2 * math.pi * f
    Kb = design.D @ design.feedback(main)
    A = np.block([[lin["A"], lin["B"]], [-w * Kb, -w * np.eye(4)]])
    G = np.vstack([lin["G"], np.zeros((4, 4))])
    C = _outputs(lin, np.eye(4))
    return CarLinear(A, G, C, np.zeros((C.shape[0], 4)), f"{main.upper()}-ideal car ({f:g} Hz force loops)")


# --- the gate ---------------------------------------------------------------------------
def _z(p: complex) -> str:
    return f"{p.real:.6g}{p.imag:+.6g}j"


def monodromy(design: CarDesign, main: str, T: float, a_f: float | None) -> np.ndarray:
    """The combined sampled loop over one body period: plant ZOH over T with the force
    of each corner its command-filter state (a_f None: the force is the command,
    held), the body law sampled at phase 0 and held for n_body force samples."""
    lin, D, n, mp = design.lin, design.D, design.n_body, design.modal
    m = N_MODAL
    # the body modes only (z = T X): the warp is passive, and neutral to a static twist
    Kb = (design.feedback(main) @ mp["Ti"])[:, :m]
    Bz = (mp["T"] @ lin["B"])[:m]
    Phi, Gam = LinearSystem(mp["A"], Bz, np.eye(m), np.zeros((m, 4)), ()).zoh(T)
    e = 0.0 if a_f is None else math.exp(-a_f * T)
    ns, nf, nu = m, 4, 3
    Z = np.zeros
    # xi = [X, x_f, u_held]; x_f the forces' filter states (the force applied over a sample)
    A_fresh = np.block([[Phi, Gam, Z((ns, nu))],
                        [-(1 - e) * D @ Kb, e * np.eye(nf), Z((nf, nu))],
                        [-Kb, Z((nu, nf)), Z((nu, nu))]])
    A_held = np.block([[Phi, Gam, Z((ns, nu))],
                       [Z((nf, ns)), e * np.eye(nf), (1 - e) * D],
                       [Z((nu, ns)), Z((nu, nf)), np.eye(nu)]])
    M = A_fresh
    for _ in range(n - 1):
        M = A_held @ M
    return M


GATE_KEYS = {"lq": "vehicle.ride_heave", "sky": "vehicle.zeta_sky"}


def gate(cfg: Config, design: CarDesign, mains, laws) -> None:
    """Every check of the module docstring for the body laws `mains` ("lq", "sky")
    over the force laws `laws` (ForceLaw values)."""
    T = float(cfg["sample"]["T"])
    for main in dict.fromkeys(mains):
        key = GATE_KEYS[main]
        mp, m = design.modal, N_MODAL
        Kb = (design.feedback(main) @ mp["Ti"])[:, :m]
        poles = np.linalg.eigvals(mp["A"] - mp["B"] @ Kb)
        p = complex(poles[np.argmax(poles.real)])
        if not p.real < 0:
            raise ConfigError(f"{key}: the {main} body loop does not stabilise the car with ideal "
                              f"forces: pole at {_z(p)} rad/s (need Re < 0)")
        for law in dict.fromkeys(laws):
            a_f = float(cfg[law.section]["a_f"]) if law.sample_checked else None
            z = np.linalg.eigvals(monodromy(design, main, T, a_f))
            worst = complex(z[np.argmax(np.abs(z))])
            if not abs(worst) < 1:
                raise ConfigError(f"vehicle.T_body: the {main} body loop sampled every {design.n_body} "
                                  f"force-loop samples ({law.title} command filter) is unstable: "
                                  f"monodromy pole at {_z(worst)}, |z| = {abs(worst):.6g} (need < 1)")
    for c in car.CORNERS:
        over = cfg["vehicle"]["corners"].get(c)
        if not over:
            continue
        sections = {}
        for k, x in over.items():
            sections.setdefault(vehicle.OVERRIDABLE[k][0], {})[k] = x
        bad = [f for f in sample_check.findings(override(cfg, sections), ()) if f.severity == "error"]
        if bad:
            raise ConfigError(f"vehicle.corners.{c}: the corner's rig fails the sample-period check: "
                              + "; ".join(f"{f.key}: {f.message}" for f in bad))


def spectral_radius(design: CarDesign, main: str, T: float, a_f: float | None) -> float:
    return float(np.max(np.abs(np.linalg.eigvals(monodromy(design, main, T, a_f)))))


# --- what `marc-codegen design` prints for the car ([codegen] systems = "car") --------------
def report(cfg: Config) -> dict:
    d = compute(cfg)
    mp, m = d.modal, N_MODAL
    T = float(cfg["sample"]["T"])
    laws = {"arc": float(cfg["arc"]["a_f"]), "marc": float(cfg["marc"]["a_f"])}
    out = {"n_body": d.n_body, "T": T, "T_body": float(cfg["vehicle"]["T_body"]),
           "ride_weights_over_r2": ride_weights(cfg).tolist(), "D": d.D.tolist(),
           "K": {mode: dict(zip(car.state_names(), d.K[j].tolist())) for j, mode in enumerate(car.MODES)},
           "sky": dict(zip(car.MODES, d.sky.tolist())),
           "poles_warp": [[z.real, z.imag] for z in np.linalg.eigvals(mp["A_warp"])]}
    for main in ("lq", "sky"):
        Kb = (d.feedback(main) @ mp["Ti"])[:, :m]
        out[f"poles_{main}"] = [[z.real, z.imag] for z in np.linalg.eigvals(mp["A"] - mp["B"] @ Kb)]
        out[f"sampled_radius_{main}"] = {law: spectral_radius(d, main, T, a_f) for law, a_f in laws.items()}
    return out


def format_report(r: dict) -> list[str]:
    from ..mainloop.report import _fmt_poles
    lines = ["", f"Full car ([vehicle]): body loop every {r['n_body']} force-loop samples "
                 f"(T_body = {r['T_body']:g} s, T = {r['T']:g} s)",
             "  modal LQ, ride weights / r2 (heave, pitch, roll) = "
             + ", ".join(f"{w:.4g}" for w in r["ride_weights_over_r2"]),
             "  K (u = -K X), per mode, on fl's X1..X3 and v_z, w_pitch, w_roll:"]
    for mode, row in r["K"].items():
        lines.append(f"    {mode:<6}" + " ".join(f"{row[k]: .4g}" for k in ("fl_tyre", "fl_v_w", "fl_stroke",
                                                                           "v_z", "w_pitch", "w_roll")))
    lines += [f"  poles of the body modes, LQ, ideal forces: {_fmt_poles(r['poles_lq'])}",
              "  skyhook gains (heave N s/m, pitch and roll N m s/rad): "
              + ", ".join(f"{v:.5g}" for v in r["sky"].values()),
              f"  poles of the body modes, skyhook: {_fmt_poles(r['poles_sky'])}",
              f"  warp (passive, not commanded): {_fmt_poles(r['poles_warp'])}",
              "  combined sampled loop, spectral radius over one body period (need < 1):"]
    for main in ("lq", "sky"):
        lines.append(f"    {main:<4}" + ", ".join(f"{law.upper()} filter {v:.6f}"
                                                 for law, v in r[f"sampled_radius_{main}"].items()))
    return lines
