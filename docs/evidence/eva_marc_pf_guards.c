/* EVA harness of marc_pf_step (double), written by `marc-codegen evidence`. */
#include <stdint.h>
#include <string.h>
#include "eva_libm.h"
#include "marc_pf.h"
#include "__fc_builtin.h"

static marc_pf_params_t p;
static marc_pf_state_t x;
static marc_pf_inputs_t u;
static marc_pf_outputs_t y;

static double special(int kind, double beyond)
{
    static const unsigned long long bits[3] = {0x7ff8000000000000ULL, 0x7ff0000000000000ULL, 0xfff0000000000000ULL};
    double v;
    if (kind < 3) {
        memcpy(&v, &bits[kind], sizeof v);
        return v;
    }
    v = Frama_C_double_interval(beyond, 1.7976931348623157e308);
    return (kind == 3) ? v : -v;
}

static void load_params(void)
{
    p.F_max = 0x1.d4c0000000000p+13;
    p.v_max = 0x1.8000000000000p+1;
    p.A_p = 0x1.205bc01a36e2fp-10;
    p.V = 0x1.e68a0d349be90p-14;
    p.beta = 0x1.4fb1800000000p+25;
    p.k_as = 0x1.6666666666666p-1;
    p.k_p = 0x0.0p+0;
    p.K_xd = 0x1.3a92a30553261p-10;
    p.P_s = 0x1.a4d2940000000p+22;
    p.K_sv = 0x1.013a92a305532p-6;
    p.x_sp_max = 0x1.0624dd2f1a9fcp-10;
    p.dp_min = 0x1.0d5391eb851ecp+16;
    p.c1 = 0x1.9000000000000p+6;
    p.eps11 = 0x1.3880000000000p+16;
    p.eps12 = 0x1.3880000000000p+16;
    p.d_M = 0x0.0p+0;
    p.theta_1m = 0x1.999999999999ap-4;
    p.theta_1M = 0x1.0000000000000p+1;
    p.a_f = 0x1.f000000000000p+5;
    p.gamma_1 = 0x1.999999999999ap-5;
    p.pi_delta = 0x1.999999999999ap-5;
    p.kappa = 0x1.0000000000000p-1;
    p.T = 0x1.a36e2eb1c432dp-13;
    p.adapt = 1U;
    p.Pi_1 = 0x1.e666666666666p+0;
    p.k_f_m = 0x0.0p+0;
    p.k_f_M = 0x1.d4c0000000000p+14;
    p.kappa_d = 0x1.3333333333333p-2;
    p.tau_d = 0x1.3333333333333p-2;
    p.sigma_e = 0x1.4000000000000p+2;
    p.tau_R = 0x1.0000000000000p+0;
    p.tau_forget = 0x1.2c00000000000p+9;
    p.f_e = 0x1.4000000000000p+3;
    p.sd_excited = 0x1.999999999999ap-6;
    p.theta_hat0 = 0x1.0000000000000p-1;
    p.k_f_hat0 = 0x1.7700000000000p+11;
    p.tau = 0x1.2d77318fc5048p-8;
    p.d.d0 = 0x1.de869a6077c5dp-8;
    p.d.d1 = 0x0.0p+0;
    p.d.d2 = -0x1.93d07afd4af6bp-7;
    p.d.d3 = 0x1.999999999999ap-5;
    p.d.d4 = 0x1.59be433a72a03p+18;
    p.d.d5 = 0x1.ce147ae147ae1p+1;
    p.d.d6 = 0x0.0p+0;
    p.d.d7 = 0x1.149835c85bb36p+17;
    p.d.d8 = 0x1.cec56d09759d5p-9;
    p.d.d9 = -0x1.0624dd2f1a9fcp-10;
    p.d.d10 = -0x1.9932c8ea7648fp-7;
    p.d.d11 = 0x1.f99b34dc5626ep-1;
    p.d.d12 = -0x1.a36372193c1a3p-13;
    p.d.d13 = 0x1.ffe5c9c8de6c4p-1;
    p.d.d14 = -0x1.5c8ac11670ab2p-5;
    p.d.d15 = 0x1.ea3753ee98f55p-1;
    p.d.d16 = -0x1.f507759041f5fp-1;
    p.d.d17 = 0x1.5f114df7c1420p-6;
    p.d.d18 = 0x1.9000000000000p+4;
    p.d.d19 = 0x1.69c23b7952d23p-10;
    p.d.d20 = 0x1.999999999999ap-5;
    p.d.d21 = 0x1.0666666666666p+1;
    p.d.d22 = 0x1.1e1a300000000p+26;
    p.d.d23 = 0x1.9000000000000p+4;
    p.d.d24 = 0x1.7f338afb1e1b5p-971;
    p.d.d25 = 0x1.54ce3f66e8da5p-21;
    p.d.d26 = 0x1.dc7b185e33a4fp-43;
    p.d.d27 = 0x1.c87861b38b73cp-1018;
    p.d.d28 = 0x1.4bb67a6f4de9cp+23;
    p.d.d29 = 0x1.8b2311db7d475p-24;
    p.d.d30 = 0x1.340da740da741p-2;
    p.d.d31 = 0x1.aeb0952a22fc6p-24;
    p.d.d32 = 0x1.9c9a2ce74f50bp-999;
    p.d.d33 = 0x1.ed6bca1af286cp+13;
    p.d.d34 = 0x1.09a3a61b40869p-14;
    p.d.d35 = 0x1.7ccc747fb57efp-10;
    p.d.d36 = 0x1.5833f128cfc4bp+9;
    p.d.d37 = 0x1.f9b0be140ad42p-1;
    p.d.sealed = 1296126531U;
}

static void inputs_in_box(void)
{
    u.F_d = Frama_C_double_interval(-0x1.d4c0000000000p+13, 0x1.d4c0000000000p+13);
    u.F = Frama_C_double_interval(-0x1.d4c0000000000p+13, 0x1.d4c0000000000p+13);
    u.F_m = Frama_C_double_interval(-0x1.d4c0000000000p+13, 0x1.d4c0000000000p+13);
    u.v_rel = Frama_C_double_interval(-0x1.8000000000000p+1, 0x1.8000000000000p+1);
}

static void state_in_box(void)
{
    x.x_f = Frama_C_double_interval(-0x1.d4c000001421fp+13, 0x1.d4c000001421fp+13);
    x.theta_hat = Frama_C_double_interval(0x1.9999999988020p-5, 0x1.0666666671ab8p+1);
    x.k_f_hat = Frama_C_double_interval(0x0.0p+0, 0x1.d4c000001421fp+14);
    x.mu_hat = Frama_C_double_interval(-0x1.72cd7cf604d14p-9, 0x1.72cd7cf604d14p-9);
    x.P11 = Frama_C_double_interval(0x0.0p+0, 0x1.340da740e637dp-2);
    x.P12 = Frama_C_double_interval(-0x1.ca3a4b557c966p-12, 0x1.ca3a4b557c966p-12);
    x.P13 = Frama_C_double_interval(-0x1.28e000000cc03p+12, 0x1.28e000000cc03p+12);
    x.P22 = Frama_C_double_interval(0x0.0p+0, 0x1.54ce3f66f77d9p-21);
    x.P23 = Frama_C_double_interval(-0x1.b9999999ac911p+2, 0x1.b9999999ac911p+2);
    x.P33 = Frama_C_double_interval(0x0.0p+0, 0x1.1e1a30000c49cp+26);
    x.Omega = Frama_C_double_interval(-0x1.a01e9f1980152p+14, 0x1.a01e9f1980152p+14);
    x.Omega_t = Frama_C_double_interval(-0x1.b7fdcfdcc32e4p+22, 0x1.b7fdcfdcc32e4p+22);
    x.Omega_0 = Frama_C_double_interval(-0x1.8a7bab414ddebp+19, 0x1.8a7bab414ddebp+19);
    x.x_m = Frama_C_double_interval(-0x1.0a8f0ddf45fc0p-10, 0x1.0a8f0ddf45fc0p-10);
    x.R_hat = Frama_C_double_interval(0x0.0p+0, 0x1.266af41a00e41p+40);
    x.y_f = Frama_C_double_interval(-0x1.b6813d550f47ap+19, 0x1.b6813d550f47ap+19);
    x.Om_f = Frama_C_double_interval(-0x1.502a7027641fep+15, 0x1.502a7027641fep+15);
    x.Ot_f = Frama_C_double_interval(-0x1.cac97e520477cp+22, 0x1.cac97e520477cp+22);
    x.zf_f = Frama_C_double_interval(-0x1.80000000107e2p+1, 0x1.80000000107e2p+1);
}

/* case 1: F_d: plus_inf */
static void case_1(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_d = special(1, 0x1.d4c0000000001p+13);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_d_plus_inf: (fb & 1U) != 0; */
    }
    /*@ assert g_F_d_plus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_d_plus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_d_plus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_F_d_plus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_d_plus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_d_plus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_d_plus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_d_plus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_d_plus_inf_out_e1: \is_finite(y.e1); */
    /*@ assert g_F_d_plus_inf_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_F_d_plus_inf_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_F_d_plus_inf_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_F_d_plus_inf_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_F_d_plus_inf_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_F_d_plus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_d_plus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_d_plus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_d_plus_inf_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_F_d_plus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_F_d_plus_inf_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_d_plus_inf_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_F_d_plus_inf_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_F_d_plus_inf_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_F_d_plus_inf_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_F_d_plus_inf_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_F_d_plus_inf_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_F_d_plus_inf_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_F_d_plus_inf_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_F_d_plus_inf_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_F_d_plus_inf_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_F_d_plus_inf_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_F_d_plus_inf_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_F_d_plus_inf_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_F_d_plus_inf_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_F_d_plus_inf_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_F_d_plus_inf_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 2: F_d: minus_inf */
static void case_2(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_d = special(2, 0x1.d4c0000000001p+13);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_d_minus_inf: (fb & 1U) != 0; */
    }
    /*@ assert g_F_d_minus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_d_minus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_d_minus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_F_d_minus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_d_minus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_d_minus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_d_minus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_d_minus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_d_minus_inf_out_e1: \is_finite(y.e1); */
    /*@ assert g_F_d_minus_inf_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_F_d_minus_inf_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_F_d_minus_inf_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_F_d_minus_inf_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_F_d_minus_inf_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_F_d_minus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_d_minus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_d_minus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_d_minus_inf_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_F_d_minus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_F_d_minus_inf_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_d_minus_inf_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_F_d_minus_inf_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_F_d_minus_inf_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_F_d_minus_inf_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_F_d_minus_inf_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_F_d_minus_inf_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_F_d_minus_inf_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_F_d_minus_inf_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_F_d_minus_inf_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_F_d_minus_inf_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_F_d_minus_inf_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_F_d_minus_inf_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_F_d_minus_inf_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_F_d_minus_inf_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_F_d_minus_inf_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_F_d_minus_inf_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 3: F_d: above */
static void case_3(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_d = special(3, 0x1.d4c0000000001p+13);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_d_above: (fb & 1U) != 0; */
    }
    /*@ assert g_F_d_above_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_d_above_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_d_above_out_u: \is_finite(y.u); */
    /*@ assert g_F_d_above_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_d_above_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_d_above_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_d_above_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_d_above_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_d_above_out_e1: \is_finite(y.e1); */
    /*@ assert g_F_d_above_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_F_d_above_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_F_d_above_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_F_d_above_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_F_d_above_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_F_d_above_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_d_above_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_d_above_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_d_above_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_F_d_above_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_F_d_above_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_d_above_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_F_d_above_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_F_d_above_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_F_d_above_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_F_d_above_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_F_d_above_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_F_d_above_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_F_d_above_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_F_d_above_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_F_d_above_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_F_d_above_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_F_d_above_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_F_d_above_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_F_d_above_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_F_d_above_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_F_d_above_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 4: F_d: below */
static void case_4(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_d = special(4, 0x1.d4c0000000001p+13);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_d_below: (fb & 1U) != 0; */
    }
    /*@ assert g_F_d_below_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_d_below_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_d_below_out_u: \is_finite(y.u); */
    /*@ assert g_F_d_below_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_d_below_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_d_below_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_d_below_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_d_below_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_d_below_out_e1: \is_finite(y.e1); */
    /*@ assert g_F_d_below_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_F_d_below_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_F_d_below_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_F_d_below_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_F_d_below_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_F_d_below_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_d_below_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_d_below_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_d_below_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_F_d_below_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_F_d_below_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_d_below_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_F_d_below_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_F_d_below_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_F_d_below_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_F_d_below_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_F_d_below_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_F_d_below_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_F_d_below_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_F_d_below_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_F_d_below_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_F_d_below_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_F_d_below_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_F_d_below_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_F_d_below_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_F_d_below_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_F_d_below_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 5: F: plus_inf */
static void case_5(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F = special(1, 0x1.d4c0000000001p+13);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_plus_inf: (fb & 2U) != 0; */
    }
    /*@ assert g_F_plus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_plus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_plus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_F_plus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_plus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_plus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_plus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_plus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_plus_inf_out_e1: \is_finite(y.e1); */
    /*@ assert g_F_plus_inf_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_F_plus_inf_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_F_plus_inf_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_F_plus_inf_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_F_plus_inf_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_F_plus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_plus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_plus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_plus_inf_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_F_plus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_F_plus_inf_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_plus_inf_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_F_plus_inf_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_F_plus_inf_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_F_plus_inf_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_F_plus_inf_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_F_plus_inf_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_F_plus_inf_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_F_plus_inf_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_F_plus_inf_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_F_plus_inf_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_F_plus_inf_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_F_plus_inf_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_F_plus_inf_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_F_plus_inf_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_F_plus_inf_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_F_plus_inf_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 6: F: minus_inf */
static void case_6(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F = special(2, 0x1.d4c0000000001p+13);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_minus_inf: (fb & 2U) != 0; */
    }
    /*@ assert g_F_minus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_minus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_minus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_F_minus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_minus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_minus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_minus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_minus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_minus_inf_out_e1: \is_finite(y.e1); */
    /*@ assert g_F_minus_inf_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_F_minus_inf_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_F_minus_inf_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_F_minus_inf_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_F_minus_inf_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_F_minus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_minus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_minus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_minus_inf_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_F_minus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_F_minus_inf_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_minus_inf_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_F_minus_inf_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_F_minus_inf_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_F_minus_inf_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_F_minus_inf_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_F_minus_inf_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_F_minus_inf_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_F_minus_inf_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_F_minus_inf_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_F_minus_inf_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_F_minus_inf_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_F_minus_inf_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_F_minus_inf_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_F_minus_inf_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_F_minus_inf_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_F_minus_inf_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 7: F: above */
static void case_7(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F = special(3, 0x1.d4c0000000001p+13);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_above: (fb & 2U) != 0; */
    }
    /*@ assert g_F_above_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_above_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_above_out_u: \is_finite(y.u); */
    /*@ assert g_F_above_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_above_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_above_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_above_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_above_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_above_out_e1: \is_finite(y.e1); */
    /*@ assert g_F_above_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_F_above_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_F_above_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_F_above_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_F_above_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_F_above_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_above_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_above_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_above_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_F_above_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_F_above_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_above_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_F_above_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_F_above_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_F_above_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_F_above_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_F_above_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_F_above_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_F_above_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_F_above_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_F_above_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_F_above_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_F_above_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_F_above_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_F_above_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_F_above_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_F_above_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 8: F: below */
static void case_8(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F = special(4, 0x1.d4c0000000001p+13);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_below: (fb & 2U) != 0; */
    }
    /*@ assert g_F_below_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_below_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_below_out_u: \is_finite(y.u); */
    /*@ assert g_F_below_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_below_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_below_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_below_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_below_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_below_out_e1: \is_finite(y.e1); */
    /*@ assert g_F_below_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_F_below_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_F_below_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_F_below_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_F_below_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_F_below_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_below_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_below_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_below_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_F_below_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_F_below_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_below_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_F_below_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_F_below_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_F_below_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_F_below_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_F_below_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_F_below_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_F_below_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_F_below_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_F_below_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_F_below_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_F_below_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_F_below_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_F_below_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_F_below_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_F_below_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 9: F_m: plus_inf */
static void case_9(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_m = special(1, 0x1.d4c0000000001p+13);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_m_plus_inf: (fb & 4U) != 0; */
    }
    /*@ assert g_F_m_plus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_m_plus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_m_plus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_F_m_plus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_m_plus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_m_plus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_m_plus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_m_plus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_m_plus_inf_out_e1: \is_finite(y.e1); */
    /*@ assert g_F_m_plus_inf_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_F_m_plus_inf_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_F_m_plus_inf_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_F_m_plus_inf_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_F_m_plus_inf_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_F_m_plus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_m_plus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_m_plus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_m_plus_inf_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_F_m_plus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_F_m_plus_inf_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_m_plus_inf_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_F_m_plus_inf_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_F_m_plus_inf_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_F_m_plus_inf_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_F_m_plus_inf_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_F_m_plus_inf_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_F_m_plus_inf_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_F_m_plus_inf_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_F_m_plus_inf_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_F_m_plus_inf_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_F_m_plus_inf_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_F_m_plus_inf_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_F_m_plus_inf_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_F_m_plus_inf_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_F_m_plus_inf_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_F_m_plus_inf_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 10: F_m: minus_inf */
static void case_10(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_m = special(2, 0x1.d4c0000000001p+13);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_m_minus_inf: (fb & 4U) != 0; */
    }
    /*@ assert g_F_m_minus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_m_minus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_m_minus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_F_m_minus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_m_minus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_m_minus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_m_minus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_m_minus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_m_minus_inf_out_e1: \is_finite(y.e1); */
    /*@ assert g_F_m_minus_inf_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_F_m_minus_inf_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_F_m_minus_inf_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_F_m_minus_inf_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_F_m_minus_inf_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_F_m_minus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_m_minus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_m_minus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_m_minus_inf_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_F_m_minus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_F_m_minus_inf_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_m_minus_inf_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_F_m_minus_inf_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_F_m_minus_inf_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_F_m_minus_inf_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_F_m_minus_inf_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_F_m_minus_inf_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_F_m_minus_inf_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_F_m_minus_inf_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_F_m_minus_inf_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_F_m_minus_inf_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_F_m_minus_inf_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_F_m_minus_inf_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_F_m_minus_inf_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_F_m_minus_inf_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_F_m_minus_inf_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_F_m_minus_inf_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 11: F_m: above */
static void case_11(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_m = special(3, 0x1.d4c0000000001p+13);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_m_above: (fb & 4U) != 0; */
    }
    /*@ assert g_F_m_above_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_m_above_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_m_above_out_u: \is_finite(y.u); */
    /*@ assert g_F_m_above_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_m_above_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_m_above_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_m_above_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_m_above_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_m_above_out_e1: \is_finite(y.e1); */
    /*@ assert g_F_m_above_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_F_m_above_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_F_m_above_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_F_m_above_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_F_m_above_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_F_m_above_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_m_above_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_m_above_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_m_above_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_F_m_above_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_F_m_above_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_m_above_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_F_m_above_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_F_m_above_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_F_m_above_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_F_m_above_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_F_m_above_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_F_m_above_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_F_m_above_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_F_m_above_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_F_m_above_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_F_m_above_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_F_m_above_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_F_m_above_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_F_m_above_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_F_m_above_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_F_m_above_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 12: F_m: below */
static void case_12(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_m = special(4, 0x1.d4c0000000001p+13);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_m_below: (fb & 4U) != 0; */
    }
    /*@ assert g_F_m_below_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_m_below_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_m_below_out_u: \is_finite(y.u); */
    /*@ assert g_F_m_below_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_m_below_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_m_below_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_m_below_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_m_below_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_m_below_out_e1: \is_finite(y.e1); */
    /*@ assert g_F_m_below_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_F_m_below_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_F_m_below_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_F_m_below_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_F_m_below_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_F_m_below_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_m_below_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_m_below_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_m_below_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_F_m_below_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_F_m_below_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_m_below_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_F_m_below_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_F_m_below_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_F_m_below_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_F_m_below_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_F_m_below_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_F_m_below_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_F_m_below_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_F_m_below_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_F_m_below_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_F_m_below_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_F_m_below_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_F_m_below_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_F_m_below_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_F_m_below_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_F_m_below_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 13: v_rel: plus_inf */
static void case_13(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.v_rel = special(1, 0x1.8000000000001p+1);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_v_rel_plus_inf: (fb & 8U) != 0; */
    }
    /*@ assert g_v_rel_plus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_v_rel_plus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_v_rel_plus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_v_rel_plus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_v_rel_plus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_v_rel_plus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_v_rel_plus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_v_rel_plus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_v_rel_plus_inf_out_e1: \is_finite(y.e1); */
    /*@ assert g_v_rel_plus_inf_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_v_rel_plus_inf_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_v_rel_plus_inf_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_v_rel_plus_inf_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_v_rel_plus_inf_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_v_rel_plus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_v_rel_plus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_v_rel_plus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_v_rel_plus_inf_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_v_rel_plus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_v_rel_plus_inf_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_v_rel_plus_inf_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_v_rel_plus_inf_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_v_rel_plus_inf_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_v_rel_plus_inf_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_v_rel_plus_inf_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_v_rel_plus_inf_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_v_rel_plus_inf_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_v_rel_plus_inf_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_v_rel_plus_inf_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_v_rel_plus_inf_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_v_rel_plus_inf_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_v_rel_plus_inf_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_v_rel_plus_inf_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_v_rel_plus_inf_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_v_rel_plus_inf_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_v_rel_plus_inf_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 14: v_rel: minus_inf */
static void case_14(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.v_rel = special(2, 0x1.8000000000001p+1);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_v_rel_minus_inf: (fb & 8U) != 0; */
    }
    /*@ assert g_v_rel_minus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_v_rel_minus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_v_rel_minus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_v_rel_minus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_v_rel_minus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_v_rel_minus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_v_rel_minus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_v_rel_minus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_v_rel_minus_inf_out_e1: \is_finite(y.e1); */
    /*@ assert g_v_rel_minus_inf_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_v_rel_minus_inf_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_v_rel_minus_inf_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_v_rel_minus_inf_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_v_rel_minus_inf_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_v_rel_minus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_v_rel_minus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_v_rel_minus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_v_rel_minus_inf_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_v_rel_minus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_v_rel_minus_inf_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_v_rel_minus_inf_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_v_rel_minus_inf_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_v_rel_minus_inf_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_v_rel_minus_inf_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_v_rel_minus_inf_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_v_rel_minus_inf_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_v_rel_minus_inf_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_v_rel_minus_inf_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_v_rel_minus_inf_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_v_rel_minus_inf_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_v_rel_minus_inf_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_v_rel_minus_inf_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_v_rel_minus_inf_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_v_rel_minus_inf_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_v_rel_minus_inf_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_v_rel_minus_inf_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 15: v_rel: above */
static void case_15(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.v_rel = special(3, 0x1.8000000000001p+1);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_v_rel_above: (fb & 8U) != 0; */
    }
    /*@ assert g_v_rel_above_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_v_rel_above_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_v_rel_above_out_u: \is_finite(y.u); */
    /*@ assert g_v_rel_above_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_v_rel_above_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_v_rel_above_out_z1: \is_finite(y.z1); */
    /*@ assert g_v_rel_above_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_v_rel_above_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_v_rel_above_out_e1: \is_finite(y.e1); */
    /*@ assert g_v_rel_above_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_v_rel_above_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_v_rel_above_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_v_rel_above_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_v_rel_above_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_v_rel_above_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_v_rel_above_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_v_rel_above_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_v_rel_above_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_v_rel_above_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_v_rel_above_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_v_rel_above_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_v_rel_above_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_v_rel_above_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_v_rel_above_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_v_rel_above_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_v_rel_above_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_v_rel_above_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_v_rel_above_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_v_rel_above_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_v_rel_above_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_v_rel_above_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_v_rel_above_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_v_rel_above_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_v_rel_above_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_v_rel_above_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_v_rel_above_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 16: v_rel: below */
static void case_16(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.v_rel = special(4, 0x1.8000000000001p+1);
    marc_pf_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_v_rel_below: (fb & 8U) != 0; */
    }
    /*@ assert g_v_rel_below_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_v_rel_below_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_v_rel_below_out_u: \is_finite(y.u); */
    /*@ assert g_v_rel_below_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_v_rel_below_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_v_rel_below_out_z1: \is_finite(y.z1); */
    /*@ assert g_v_rel_below_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_v_rel_below_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_v_rel_below_out_e1: \is_finite(y.e1); */
    /*@ assert g_v_rel_below_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_v_rel_below_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_v_rel_below_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_v_rel_below_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_v_rel_below_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_v_rel_below_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_v_rel_below_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_v_rel_below_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_v_rel_below_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_v_rel_below_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_v_rel_below_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_v_rel_below_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_v_rel_below_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_v_rel_below_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_v_rel_below_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_v_rel_below_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_v_rel_below_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_v_rel_below_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_v_rel_below_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_v_rel_below_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_v_rel_below_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_v_rel_below_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_v_rel_below_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_v_rel_below_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_v_rel_below_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_v_rel_below_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_v_rel_below_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

/* case 17: every input +inf */
static void case_17(void)
{
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_d = special(1, 0.0);
    u.F = special(1, 0.0);
    u.F_m = special(1, 0.0);
    u.v_rel = special(1, 0.0);
    marc_pf_step(&p, &x, &u, &y);
    /*@ assert g_all_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_all_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_all_inf_out_u: \is_finite(y.u); */
    /*@ assert g_all_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_all_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_all_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_all_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_all_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_all_inf_out_e1: \is_finite(y.e1); */
    /*@ assert g_all_inf_out_k_f_hat: \is_finite(y.k_f_hat); */
    /*@ assert g_all_inf_out_lam_hat: \is_finite(y.lam_hat); */
    /*@ assert g_all_inf_out_tau_hat: \is_finite(y.tau_hat); */
    /*@ assert g_all_inf_out_theta_sd: \is_finite(y.theta_sd); */
    /*@ assert g_all_inf_out_zeta: \is_finite(y.zeta); */
    /*@ assert g_all_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_all_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_all_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_all_inf_box_x_f: \is_finite(x.x_f) && -0x1.d4c000001421fp+13 <= x.x_f <= 0x1.d4c000001421fp+13; */
    /*@ assert g_all_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert g_all_inf_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert g_all_inf_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert g_all_inf_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert g_all_inf_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert g_all_inf_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert g_all_inf_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert g_all_inf_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert g_all_inf_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert g_all_inf_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert g_all_inf_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert g_all_inf_box_Omega_0: \is_finite(x.Omega_0) && -0x1.8a7bab414ddebp+19 <= x.Omega_0 <= 0x1.8a7bab414ddebp+19; */
    /*@ assert g_all_inf_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert g_all_inf_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.266af41a00e41p+40; */
    /*@ assert g_all_inf_box_y_f: \is_finite(x.y_f) && -0x1.b6813d550f47ap+19 <= x.y_f <= 0x1.b6813d550f47ap+19; */
    /*@ assert g_all_inf_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert g_all_inf_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert g_all_inf_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

int main(void)
{
    {
        marc_pf_params_t q;
        marc_pf_state_t xq;
        marc_pf_init(&q, &xq);
    }
    load_params();
    case_1();
    case_2();
    case_3();
    case_4();
    case_5();
    case_6();
    case_7();
    case_8();
    case_9();
    case_10();
    case_11();
    case_12();
    case_13();
    case_14();
    case_15();
    case_16();
    case_17();
    return 0;
}
