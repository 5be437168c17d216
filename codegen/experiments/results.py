"""The numbers REPORT.md shows, as frozen dataclasses read from the experiments' JSON.

The experiment modules return plain dicts (cleaned to JSON by runner.py and written
to experiments.json unchanged); `Experiments.from_json` converts them at the report's
boundary (codegen.jsondata, the bench's convention too), so a missing or renamed number fails here, by name, not in the template.
Field names are the JSON keys.  Lists printed as they are (seeds, K, noise levels)
stay lists.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..jsondata import from_json as _pick    # the one JSON-to-dataclass convention


@dataclass(frozen=True)
class Timing:
    total_s: float
    compile_s: float
    force_loop_s: float
    complete_system_s: float
    estimation_s: float
    jobs: int = 1     # 2: the estimation ran in a second process beside the other two


@dataclass(frozen=True)
class PDSearch:
    kp: float
    kd: float
    criterion: str
    grid_kp: int      # grid points of the search
    grid_kd: int


@dataclass(frozen=True)
class Notch:
    freq_Hz: float
    gain: float


@dataclass(frozen=True)
class ForceLoop:
    amplitude_N: float
    freq_Hz: list
    noise_std: dict
    pd_search: PDSearch
    bandwidth_3dB_Hz: dict          # label -> Hz or None
    upper_3dB_Hz: dict
    low_frequency_notch: dict       # label -> Notch
    within_3dB_of_ideal: dict       # label -> [[lo, hi], ...]
    within_3dB_of_command: dict
    rms_error_N: dict               # "5Hz" / "10Hz" -> label -> RMS of F_m - F_d
    figures: list

    @classmethod
    def from_json(cls, d: dict) -> "ForceLoop":
        ps = d["pd_search"]
        return _pick(cls, {**d, "rms_error_N": {f: {k: v["rms_error_N"] for k, v in laws.items()}
                                                for f, laws in d["time_plots"].items()}},
                     pd_search=lambda _: PDSearch(ps["kp"], ps["kd"], ps["criterion"],
                                                  len(ps["grid"]["kp"]), len(ps["grid"]["kd"])),
                     low_frequency_notch=lambda n: {k: _pick(Notch, v) for k, v in n.items()})


@dataclass(frozen=True)
class SystemBands:
    below_passive: list
    within_3dB_of_LQ_ideal: list | None = None


@dataclass(frozen=True)
class RoadIndices:
    rms_acc_c: float
    rms_travel: float
    peak_travel: float
    dtl_ratio: float
    rms_acc_c_wk: float | None = None     # ISO 2631-1 Wk-weighted RMS x_c''


@dataclass(frozen=True)
class RandomRoad:
    kind: str
    duration_s: float
    skipped_s: float
    rms_xr_dot: float
    indices: dict                   # system -> RoadIndices
    vs_passive: dict                # system -> RoadIndices (ratios)
    spool_saturated_fraction: dict

    @classmethod
    def from_json(cls, d: dict) -> "RandomRoad":
        ix = lambda m: {k: _pick(RoadIndices, v) for k, v in m.items()}  # noqa: E731
        return _pick(cls, d, indices=ix, vs_passive=ix)


@dataclass(frozen=True)
class CompleteSystem:
    road_amplitude_m_per_s: float
    freq_Hz: list
    K: list
    noise_std: dict
    available: list
    bands: dict                     # system -> output -> SystemBands
    road: RandomRoad
    figures: list

    @classmethod
    def from_json(cls, d: dict) -> "CompleteSystem":
        return _pick(cls, d, road=RandomRoad.from_json,
                     bands=lambda b: {k: {o: _pick(SystemBands, v) for o, v in outs.items()}
                                      for k, outs in b.items()})


@dataclass(frozen=True)
class EstimationRun:
    theta_ratio: float
    rms_x_sp_m: float
    rms_z1_N: float
    lost_stability_at_s: float | None
    k_f_ratio: float | None = None
    identifier_faults: int | None = None               # MARC runs only
    time_theta_hat_at_lower_bound_s: float | None = None
    bad_fraction_after_onset: float | None = None
    healthy: bool | None = None                         # metrics.HEALTH_RULE


@dataclass(frozen=True)
class EstimationRoad:
    kind: str
    level_1_10Hz_m2_s2_per_Hz: float
    rms_xr_dot: float


@dataclass(frozen=True)
class Estimation:
    mode: str
    duration_s: float
    seed: int
    seeds: list
    noise_seed_offset: int
    k_f: float
    theta_1: float
    c8_gamma_1: float
    road: EstimationRoad
    c7: list                        # the C7 systems, in order
    c8: list                        # the C8 systems, in order
    per_seed: dict                  # system -> seed (str) -> EstimationRun
    runs: dict                      # other runs on `seed`: label -> EstimationRun
    spool_rms_ratio_ARC_over_MARC: float
    figures: list
    health_rule: str = ""

    @classmethod
    def from_json(cls, d: dict) -> "Estimation":
        run = lambda v: _pick(EstimationRun, v)  # noqa: E731
        return _pick(cls, d, road=lambda r: _pick(EstimationRoad, r), c7=list, c8=list,
                     per_seed=lambda p: {k: {s: run(v) for s, v in bys.items()} for k, bys in p.items()},
                     runs=lambda rs: {k: run(v) for k, v in rs.items()})

    def at(self, system: str, seed) -> EstimationRun:
        return self.per_seed[system][str(seed)]


@dataclass(frozen=True)
class Claim:
    id: str
    paper: str
    measured: str
    verdict: str


@dataclass(frozen=True)
class Experiments:
    quick: bool
    config: str
    sample_period_s: float
    seed: int
    cpus: int
    timing: Timing
    force_loop: ForceLoop
    complete_system: CompleteSystem
    estimation: Estimation
    claims: list                    # Claim, in claims.json's order

    @classmethod
    def from_json(cls, d: dict) -> "Experiments":
        return _pick(cls, {**d, "cpus": d["machine"]["cpus"], "claims": d.get("claims", [])},
                     timing=lambda t: _pick(Timing, t), force_loop=ForceLoop.from_json,
                     complete_system=CompleteSystem.from_json, estimation=Estimation.from_json,
                     claims=lambda cl: [_pick(Claim, c) for c in cl])
