/*
 * marc_hand.c - the MARC step written by hand: the floor the generated step is
 * measured against (`marc-codegen bench`, docs/step_cost.md).
 *
 * Same API and semantics as the generated marc_step (generated/marc.h), bit for
 * bit in double and float (tests/test_hand_step.py): the same operations in the
 * same order and with the same operands (no -ffast-math, -ffp-contract=off), the
 * same guards, the same signed zeros and NaN payloads.  It reads the derived
 * parameters p->d that the generated marc_prepare() fills (the d numbering is
 * the generated one); compile it next to the generated marc.c (init, reset,
 * prepare) with -DMARC_HAND_FLOAT when marc_real_t is float.
 *
 * What a hand-written step does that the generated one did not (all exact):
 * the identifier's ten finiteness tests are one short-circuit condition, not
 * ten 0/1 values and a chain of selects; the next state is written straight
 * into x (no local copy); the saturation min(., max(., 0)) drops the NaN test of
 * an argument that cannot be NaN; x_sp / K_sv is not computed on a fault.
 */
#include <math.h>
#include "marc.h"

#ifdef MARC_HAND_FLOAT
#define K(c) c##F
#define FABS fabsf
#define SQRT sqrtf
#define TANH tanhf
#else
#define K(c) c
#define FABS fabs
#define SQRT sqrt
#define TANH tanh
#endif

#define SEAL 0x4D415243U
/* finite and not huge: the identifier's test of each next state */
#define FIN(v) (FABS(v) <= K(1e+30))

typedef marc_real_t real;

/* C99 fmax / fmin with the first argument on a tie (+0, -0), as the generated code */
static inline real max_(real a, real b)
{
    return ((a >= b) || (isnan(b) != 0)) ? a : b;
}

static inline real min_(real a, real b)
{
    return ((a <= b) || (isnan(b) != 0)) ? a : b;
}

static inline real sign_(real a)
{
    return (a < K(0.0)) ? K(-1.0) : ((a > K(0.0)) ? K(1.0) : a);
}

void marc_hand_step(const marc_params_t *p, marc_state_t *x, const marc_inputs_t *u_in,
                    marc_outputs_t *y);

void marc_hand_step(const marc_params_t *p, marc_state_t *x, const marc_inputs_t *u_in,
                    marc_outputs_t *y)
{
    const marc_derived_t *d = &p->d;
    unsigned int bad = 0U;
    real F_d = u_in->F_d;
    real F = u_in->F;
    real v_rel = u_in->v_rel;
    if (!(FABS(F_d) <= p->F_max)) {
        F_d = K(0.0);
        bad |= 1U;
    }
    if (!(FABS(F) <= p->F_max)) {
        F = K(0.0);
        bad |= 2U;
    }
    if (!(FABS(v_rel) <= p->v_max)) {
        v_rel = K(0.0);
        bad |= 4U;
    }
    if (d->sealed != SEAL) {
        bad |= 8U;
    }
    const int started = K(0.5) < (real)x->started;
    const real th = x->theta_hat;
    const real Omega = x->Omega;
    const real k_f = x->k_f_hat;
    const real chi = x->chi;
    const real x_m = x->x_m;
    const real P1 = x->P1;
    const real P2 = x->P2;

    /* command filter, Eq. (18) */
    const real F_df = (started ? x->x_f : F_d) + K(0.0);
    const real df = d->d2 * (F_d - F_df);           /* expm1(-a_f T) (F_d - x_f) */
    const real dF = df / p->T;                        /* -dF_df */
    const real z1 = F - F_df;
    y->F_df = F_df;
    y->z1 = z1;
    /* projection pi(theta_hat) with its two tanh tails */
    const int hi = p->theta_1M < th;
    const int lo = th < p->theta_1m;
    const real below = p->theta_1m - th;
    real th_pi;
    if (hi) {
        th_pi = (p->theta_1M + p->pi_delta * TANH((th - p->theta_1M) / p->pi_delta)) + K(0.0);
    } else if (lo) {
        th_pi = (p->theta_1m - d->d3 * TANH(below / d->d3)) + K(0.0);
    } else {
        th_pi = th + K(0.0);
    }
    y->theta_hat_pi = th_pi;
    /* the control law, Eq. (7)-(8) */
    const real w8 = d->d0 * v_rel;
    const real w63 = (dF + p->c1 * z1) / th_pi;
    const real w71 = (p->beta * (w8 - d->d1 * F) + w63) / d->d4;
    const real w86 = (d->d5 * (w63 * w63) / p->eps11 + d->d6) / d->d7;
    const real w91 = th_pi * d->d4;
    const real w93 = d->d8 - p->c1 / w91;
    const real w95 = (w93 >= K(0.0)) ? w93 : K(0.0);     /* never NaN */
    const real w96 = (w86 <= w95) ? w86 : w95;
    const real w98 = w71 + z1 * w96;
    const real u = -w98;
    y->u = u;
    const real dp = max_(p->P_s - (sign_(u) * F) / p->A_p, p->dp_min);
    const real x_sp = min_(max_(-(w98 / SQRT(FABS(dp))), d->d9), p->x_sp_max);
    if (bad != 0U) {
        y->x_sp = K(0.0);
        y->i_sv = K(0.0);
    } else {
        y->x_sp = x_sp;
        y->i_sv = x_sp / p->K_sv;
    }
    y->dF_df = -dF;

    /* the identifier: prediction error, Eq. (19) */
    const real Omega_0 = (started ? x->Omega_0 : -z1) + K(0.0);
    const real psi = (started ? x->psi : -v_rel) + K(0.0);
    const real zeta0 = v_rel + psi;
    const real e1 = ((z1 - Omega * th) + Omega_0) - k_f * zeta0;
    y->e1 = e1;
    const real zeta = zeta0 + chi;
    y->zeta = zeta;
    /* the valve model and the orifice */
    const real w153 = x_sp - (((x_m - x_sp) * d->d11) * p->tau) / p->T;
    const real w159 = F - k_f * v_rel;
    const real w162 = p->P_s - (sign_(w153) * w159) / p->A_p;
    const real w168 = d->d10 + (d->d4 * FABS(w153)) / (d->d12 * SQRT(FABS(max_(w162, p->dp_min))));
    const real w172 = p->c1 + w91 * w96;
    const real chi_n = chi + p->T * (((th_pi * w168) * v_rel) - w172 * chi);
    const real psi_n = psi - (p->T * w172) * zeta0;
    const real x_m_n = x_m - d->d11 * (x_sp - x_m);
    const real Omega_0_n = Omega_0 - p->T * (w172 * Omega_0 + (dF + w172 * z1));
    const real w204 = p->beta * (w8 - d->d1 * w159) + (d->d4 * w153) * SQRT((w162 >= K(0.0)) ? w162 : K(0.0));
    const real Omega_n = Omega + p->T * (w204 - w172 * Omega);
    /* the estimates, Eq. (20)-(23) */
    const real P2_n = P2 / (K(1.0) + (d->d13 * P2) * (zeta * zeta));
    const real k_f_n = min_(max_(k_f + ((d->d14 * (P2 + p->p_2)) * zeta) * e1, p->k_f_m), p->k_f_M);
    const real w239 = Omega * e1;
    const real P1_n = P1 / (K(1.0) + ((d->d13 * P1) * (Omega * Omega)) * (p->m_1 / max_(FABS(w239), p->m_1)));
    /* the projection's pull back: never -0 (nonzero in a tail, +0 between) */
    const real pull = lo ? below : (hi ? (p->theta_1M - th) : K(0.0));
    const real th_n = min_(max_(th + d->d13 * ((p->gamma_1 * (P1 + p->p_1)) * (pull + min_(max_(w239, d->d15), p->m_1))),
                                d->d16), d->d17);
    const int ok = FIN(e1) && FIN(chi_n) && FIN(psi_n) && FIN(x_m_n) && FIN(Omega_0_n) && FIN(Omega_n) &&
                   FIN(P2_n) && FIN(k_f_n) && FIN(P1_n) && FIN(th_n);
    y->fault_id = ok ? 0U : 1U;
    y->theta_hat = th;
    y->k_f_hat = k_f;
    y->P1 = P1;
    y->fault = bad;
    if (bad == 0U) {
        x->started = 1U;
        x->x_f = F_df - df;
        if (ok) {
            x->theta_hat = th_n + K(0.0);
            x->P1 = P1_n + K(0.0);
            x->Omega = Omega_n + K(0.0);
            x->Omega_0 = Omega_0_n + K(0.0);
            x->k_f_hat = k_f_n + K(0.0);
            x->P2 = P2_n + K(0.0);
            x->x_m = x_m_n + K(0.0);
            x->psi = psi_n + K(0.0);
            x->chi = chi_n + K(0.0);
        } else {
            x->theta_hat = th + K(0.0);
            x->P1 = P1 + K(0.0);
            x->Omega = Omega + K(0.0);
            x->Omega_0 = x->Omega_0 + K(0.0);
            x->k_f_hat = k_f + K(0.0);
            x->P2 = P2 + K(0.0);
            x->x_m = x_m + K(0.0);
            x->psi = x->psi + K(0.0);
            x->chi = chi + K(0.0);
        }
    }
}
