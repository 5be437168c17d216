/*
 * lqg_marc_hand.c - the LQG-MARC step written by hand: the floor the generated
 * step is measured against (`marc-codegen bench`, docs/step_cost.md).
 *
 * Same API and semantics as the generated lqg_marc_step (generated/lqg_marc.h),
 * bit for bit in double and float (tests/test_hand_step.py): the same operations
 * in the same order and with the same operands (no -ffast-math,
 * -ffp-contract=off), the same guards, the same signed zeros and NaN payloads.
 * It reads the derived parameters p->d that the generated lqg_marc_prepare()
 * fills (the d numbering is the generated one); compile it next to the generated
 * lqg_marc.c (init, reset, prepare) with -DMARC_HAND_FLOAT when marc_real_t is
 * float.  Written as bench/hand/marc_hand.c, with the LQG main loop in front
 * (F_d = -K X_hat) and the sampled observer in the next state.
 *
 * What a hand-written step does that the generated one does not (all exact):
 * the identifier's 28 finiteness tests are one short-circuit condition, not 28
 * 0/1 values and a chain of ands; the next state is written straight into x (no
 * local copy of the whole state); the observer's measurements are read
 * unsanitised (it runs only when no input is bad); x_sp / K_sv is not computed
 * on a fault; the estimator's covariance is a 4 x 4 symmetric array in loops over
 * its upper triangle.
 */
#include <math.h>
#include "lqg_marc.h"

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

void lqg_marc_hand_step(const lqg_marc_params_t *p, lqg_marc_state_t *x, const lqg_marc_inputs_t *u_in,
                        lqg_marc_outputs_t *y);

void lqg_marc_hand_step(const lqg_marc_params_t *p, lqg_marc_state_t *x, const lqg_marc_inputs_t *u_in,
                        lqg_marc_outputs_t *y)
{
    const lqg_marc_derived_t *d = &p->d;
    uint32_t bad = 0U;
    real F = u_in->F;
    real v_rel = u_in->v_rel;
    if (!(FABS(u_in->stroke) <= p->x_max)) {
        bad |= 1U;
    }
    if (!(FABS(u_in->acc_w) <= p->a_max)) {
        bad |= 2U;
    }
    if (!(FABS(u_in->acc_c) <= p->a_max)) {
        bad |= 4U;
    }
    if (!(FABS(F) <= p->F_max)) {
        F = K(0.0);
        bad |= 8U;
    }
    if (!(FABS(v_rel) <= p->v_max)) {
        v_rel = K(0.0);
        bad |= 16U;
    }
    if (d->sealed != SEAL) {
        bad |= 32U;
    }
    const int started = K(0.5) < (real)x->started;
    const real X1 = x->X_hat1;
    const real X2 = x->X_hat2;
    const real X3 = x->X_hat3;
    const real X4 = x->X_hat4;
    const real th = x->theta_hat;
    const real Omega = x->Omega;
    const real k_f = x->k_f_hat;
    const real lam = x->lam_hat;
    const real mu = x->mu_hat;
    const real chi = x->chi;
    const real x_m = x->x_m;

    /* the main loop, F_d = -K X_hat */
    const real KX = ((p->K1 * X1 + p->K2 * X2) + p->K3 * X3) + p->K4 * X4;
    const real F_d = -KX;
    y->F_d = F_d;
    /* command filter, Eq. (18) */
    const real F_df = (started ? x->x_f : F_d) + K(0.0);
    const real df = d->d0 * (KX + F_df);             /* expm1(-a_f T) (F_df - F_d) */
    const real dF = df / p->T;
    y->F_df = F_df;
    y->dF_df = dF;
    const real z1 = F - F_df;
    y->z1 = z1;
    /* projection pi(theta_hat) with its two tanh tails */
    const int hi = p->theta_1M < th;
    const int lo = th < p->theta_1m;
    const real below = p->theta_1m - th;
    real th_pi;
    if (hi) {
        th_pi = (p->theta_1M + p->pi_delta * TANH((th - p->theta_1M) / p->pi_delta)) + K(0.0);
    } else if (lo) {
        th_pi = (p->theta_1m - d->d1 * TANH(below / d->d1)) + K(0.0);
    } else {
        th_pi = th + K(0.0);
    }
    y->theta_hat_pi = th_pi;
    /* the control law, Eq. (7)-(8) */
    const real w63 = (dF - p->c1 * z1) / th_pi;
    const real w72 = d->d2 * v_rel;
    const real w86 = (w63 - p->beta * (w72 - d->d3 * F)) / d->d4;
    const real w101 = (d->d5 * (w63 * w63) / p->eps11 + d->d6) / d->d7;
    const real w106 = th_pi * d->d4;
    const real w108 = d->d8 - p->c1 / w106;
    const real w110 = (w108 >= K(0.0)) ? w108 : K(0.0);     /* never NaN */
    const real w111 = (w101 <= w110) ? w101 : w110;
    const real u = w86 - z1 * w111;
    y->u = u;
    const real dp = max_(p->P_s - (sign_(u) * F) / p->A_p, p->dp_min);
    const real x_sp = min_(max_(u / SQRT(FABS(dp)), d->d9), p->x_sp_max);
    if (bad != 0U) {
        y->x_sp = K(0.0);
        y->i_sv = K(0.0);
    } else {
        y->x_sp = x_sp;
        y->i_sv = x_sp / p->K_sv;
    }

    /* the identifier: prediction error, Eq. (19), with the flow gain's and the valve's terms */
    const real Omega_0 = (started ? x->Omega_0 : -z1) + K(0.0);
    const real psi = (started ? x->psi : -v_rel) + K(0.0);
    const real zeta0 = v_rel + psi;
    const real e1 = ((((z1 - Omega * th) + Omega_0) - k_f * zeta0) - lam * x->Omega_b) - mu * x->Omega_t;
    y->e1 = e1;
    y->tau_hat = p->tau + mu / th_pi;
    const real sd = SQRT(x->P11);
    y->theta_sd = sd;
    y->excited = (sd <= p->sd_excited) ? K(1.0) : K(0.0);
    const real zeta = zeta0 + chi;
    y->zeta = zeta;
    /* the valve model and the orifice */
    const real xm = x_sp * d->d12 - x_m * d->d11;     /* mean spool position: x_sp (1 - k) + x_m k */
    const real sgn = sign_(xm);
    const real Fa = F - k_f * v_rel;
    const real drop = p->P_s - (sgn * Fa) / p->A_p;
    const real root = SQRT((drop >= K(0.0)) ? drop : K(0.0));
    const real f_b = (d->d4 * xm) * root;
    const real Az = p->c1 + w106 * w111;                                  /* -A_z */
    const real TAz = p->T * Az;
    const real a = K(1.0) - TAz;                      /* the filters' contraction 1 + T A_z */
    const real Omega_b_n = x->Omega_b * a + p->T * f_b;
    const real g = d->d13 + (d->d4 * FABS(xm)) / (d->d14 * SQRT(FABS(max_(drop, p->dp_min))));
    const real chi_n = chi * a + p->T * ((th_pi * g) * v_rel);
    const real psi_n = psi * a - TAz * v_rel;
    /* the regression's low-passes (d15 = -alpha, d16 = 1 - alpha) */
    const real zf = (started ? x->zf_f : zeta) + K(0.0);
    const real zf_n = zf * d->d16 - d->d15 * zeta;
    const real Ot = (started ? x->Ot_f : x->Omega_t) + K(0.0);
    const real Ot_n = Ot * d->d16 - d->d15 * x->Omega_t;
    const real Ob = (started ? x->Ob_f : x->Omega_b) + K(0.0);
    const real Ob_n = Ob * d->d16 - d->d15 * x->Omega_b;
    const real Om = (started ? x->Om_f : Omega) + K(0.0);
    const real Om_n = Om * d->d16 - d->d15 * Omega;
    const real yv = ((z1 + Omega_0) + k_f * chi);
    const real yf = (started ? x->y_f : yv) + K(0.0);
    const real yf_n = yf * d->d16 - d->d15 * yv;
    const real e = yf - ((((th * Om) + (lam * Ob)) + (mu * Ot)) + (k_f * zf));
    const real R_n = x->R_hat * d->d18 - d->d17 * (e * e);
    const real x_m_n = x_m * d->d19 - d->d10 * x_sp;
    const real Omega_0_n = Omega_0 * a + p->T * (dF - Az * z1);
    const real Omega_t_n = x->Omega_t * a - p->T * (((d->d4 * root) * (x_sp - xm)) / p->tau);
    const real Omega_n = Omega * a + p->T * (p->beta * (w72 - d->d3 * Fa) + f_b);
    /* the estimates: one update of recursive least squares (theta, lam, mu, k_f) */
    const real phi[4] = {Om, Ob, Ot, zf};
    const real P[4][4] = {{x->P11, x->P12, x->P13, x->P14}, {x->P12, x->P22, x->P23, x->P24},
                          {x->P13, x->P23, x->P33, x->P34}, {x->P14, x->P24, x->P34, x->P44}};
    real Pphi[4];
    for (int i = 0; i < 4; ++i) {
        Pphi[i] = ((P[i][0] * phi[0] + P[i][1] * phi[1]) + P[i][2] * phi[2]) + P[i][3] * phi[3];
    }
    const real q = (((phi[0] * Pphi[0]) + (phi[1] * Pphi[1])) + (phi[2] * Pphi[2])) + (phi[3] * Pphi[3]);
    const real den = ((q >= K(0.0)) ? q : K(0.0)) + max_(x->R_hat, d->d20);    /* phi' P phi >= 0 */
    real gain[4];
    for (int i = 0; i < 4; ++i) {
        gain[i] = ((real)p->adapt * Pphi[i]) / den;
    }
    const real k_f_n = min_(max_(k_f + gain[3] * e, p->k_f_m), p->k_f_M);
    const real th_n = min_(max_(th + gain[0] * e, d->d22), d->d23);
    const real mu_b = d->d21 * th_n;
    const real mu_n = min_(max_(mu + gain[2] * e, -mu_b), mu_b);
    const real lam_b = p->kappa_d * th_n;
    const real lam_n = min_(max_(lam + gain[1] * e, -lam_b), lam_b);
    /* P - K (P phi)' + Q T, then capped at P(t0) by D P D: (P(t0), Q T, tiny) per diagonal;
     * then P_ii >= 0 and |P_ij| <= (P_ii / c + c P_jj) / 2, c = sqrt(P(t0)_ii / P(t0)_jj),
     * 1 / c (ci) and c (cj) prepared */
    const real P0[4] = {d->d39, d->d32, d->d27, d->d24};
    const real QT[4] = {d->d40, d->d33, d->d28, d->d25};
    const real tiny[4] = {d->d41, d->d34, d->d29, d->d26};
    const real ci[4][4] = {{K(0.0), d->d46, d->d44, d->d42}, {K(0.0), K(0.0), d->d37, d->d35},
                           {K(0.0), K(0.0), K(0.0), d->d30}, {K(0.0), K(0.0), K(0.0), K(0.0)}};
    const real cj[4][4] = {{K(0.0), d->d47, d->d45, d->d43}, {K(0.0), K(0.0), d->d38, d->d36},
                           {K(0.0), K(0.0), K(0.0), d->d31}, {K(0.0), K(0.0), K(0.0), K(0.0)}};
    real Pd[4], D[4], Pn[4][4];
    for (int i = 0; i < 4; ++i) {
        Pd[i] = (P[i][i] - gain[i] * Pphi[i]) + QT[i];
        const real r = SQRT(P0[i] / max_(Pd[i], tiny[i]));
        D[i] = ((K(1.0) <= r) || (isnan(r) != 0)) ? K(1.0) : r;
    }
    for (int i = 0; i < 4; ++i) {
        const real v = min_((Pd[i] * D[i]) * D[i], P0[i]);
        Pn[i][i] = (v >= K(0.0)) ? v : K(0.0);
    }
    for (int i = 0; i < 4; ++i) {
        for (int j = i + 1; j < 4; ++j) {
            const real lim = K(0.5) * ((Pn[i][i] * ci[i][j]) + (cj[i][j] * Pn[j][j]));
            Pn[i][j] = min_(max_(((P[i][j] - gain[i] * Pphi[j]) * D[i]) * D[j], -lim), lim);
        }
    }
    int ok = FIN(e1) && FIN(Omega_b_n) && FIN(chi_n) && FIN(psi_n) && FIN(zf_n) && FIN(Ot_n) && FIN(Ob_n) &&
             FIN(Om_n) && FIN(yf_n) && FIN(R_n) && FIN(x_m_n) && FIN(Omega_0_n) && FIN(Omega_t_n) &&
             FIN(Omega_n) && FIN(k_f_n) && FIN(mu_n) && FIN(lam_n) && FIN(th_n);
    for (int i = 0; ok && i < 4; ++i) {
        for (int j = i; ok && j < 4; ++j) {
            ok = FIN(Pn[i][j]);
        }
    }
    y->fault_id = ok ? 0U : 1U;
    y->theta_hat = th;
    y->k_f_hat = k_f;
    y->lam_hat = lam;
    y->X_hat1 = X1;
    y->X_hat2 = X2;
    y->X_hat3 = X3;
    y->X_hat4 = X4;
    y->fault = bad;
    if (bad == 0U) {
        /* the sampled observer: X_hat+ = Phi X_hat + G_F F + L_d (stroke, acc_w, acc_c) */
        const real s = u_in->stroke;
        const real aw = u_in->acc_w;
        const real ac = u_in->acc_c;
        x->X_hat1 = ((((p->Phi11 * X1 + p->Phi12 * X2) + p->Phi13 * X3) + p->Phi14 * X4) + p->GF1 * F) +
                    ((p->Ld11 * s + p->Ld12 * aw) + p->Ld13 * ac);
        x->X_hat2 = ((((p->Phi21 * X1 + p->Phi22 * X2) + p->Phi23 * X3) + p->Phi24 * X4) + p->GF2 * F) +
                    ((p->Ld21 * s + p->Ld22 * aw) + p->Ld23 * ac);
        x->X_hat3 = ((((p->Phi31 * X1 + p->Phi32 * X2) + p->Phi33 * X3) + p->Phi34 * X4) + p->GF3 * F) +
                    ((p->Ld31 * s + p->Ld32 * aw) + p->Ld33 * ac);
        x->X_hat4 = ((((p->Phi41 * X1 + p->Phi42 * X2) + p->Phi43 * X3) + p->Phi44 * X4) + p->GF4 * F) +
                    ((p->Ld41 * s + p->Ld42 * aw) + p->Ld43 * ac);
        x->started = 1U;
        x->x_f = F_df * d->d48 + d->d0 * KX;      /* x_f (1 - c) + c F_d, once each */
        if (ok) {
            x->theta_hat = th_n + K(0.0);
            x->k_f_hat = k_f_n + K(0.0);
            x->lam_hat = lam_n + K(0.0);
            x->mu_hat = mu_n + K(0.0);
            x->P11 = Pn[0][0] + K(0.0);
            x->P12 = Pn[0][1] + K(0.0);
            x->P13 = Pn[0][2] + K(0.0);
            x->P14 = Pn[0][3] + K(0.0);
            x->P22 = Pn[1][1] + K(0.0);
            x->P23 = Pn[1][2] + K(0.0);
            x->P24 = Pn[1][3] + K(0.0);
            x->P33 = Pn[2][2] + K(0.0);
            x->P34 = Pn[2][3] + K(0.0);
            x->P44 = Pn[3][3] + K(0.0);
            x->Omega = Omega_n + K(0.0);
            x->Omega_t = Omega_t_n + K(0.0);
            x->Omega_0 = Omega_0_n + K(0.0);
            x->x_m = x_m_n + K(0.0);
            x->R_hat = R_n + K(0.0);
            x->y_f = yf_n + K(0.0);
            x->Om_f = Om_n + K(0.0);
            x->Ot_f = Ot_n + K(0.0);
            x->zf_f = zf_n + K(0.0);
            x->psi = psi_n + K(0.0);
            x->chi = chi_n + K(0.0);
            x->Omega_b = Omega_b_n + K(0.0);
            x->Ob_f = Ob_n + K(0.0);
        } else {
            x->theta_hat = th + K(0.0);
            x->k_f_hat = k_f + K(0.0);
            x->lam_hat = lam + K(0.0);
            x->mu_hat = mu + K(0.0);
            x->P11 = x->P11 + K(0.0);
            x->P12 = x->P12 + K(0.0);
            x->P13 = x->P13 + K(0.0);
            x->P14 = x->P14 + K(0.0);
            x->P22 = x->P22 + K(0.0);
            x->P23 = x->P23 + K(0.0);
            x->P24 = x->P24 + K(0.0);
            x->P33 = x->P33 + K(0.0);
            x->P34 = x->P34 + K(0.0);
            x->P44 = x->P44 + K(0.0);
            x->Omega = Omega + K(0.0);
            x->Omega_t = x->Omega_t + K(0.0);
            x->Omega_0 = x->Omega_0 + K(0.0);
            x->x_m = x_m + K(0.0);
            x->R_hat = x->R_hat + K(0.0);
            x->y_f = x->y_f + K(0.0);
            x->Om_f = x->Om_f + K(0.0);
            x->Ot_f = x->Ot_f + K(0.0);
            x->zf_f = x->zf_f + K(0.0);
            x->psi = x->psi + K(0.0);
            x->chi = chi + K(0.0);
            x->Omega_b = x->Omega_b + K(0.0);
            x->Ob_f = x->Ob_f + K(0.0);
        }
    }
}
