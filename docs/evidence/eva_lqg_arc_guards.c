/* EVA harness of lqg_arc_step (double), written by `marc-codegen evidence`. */
#include <stdint.h>
#include <string.h>
#include "eva_libm.h"
#include "lqg_arc.h"
#include "__fc_builtin.h"

static lqg_arc_params_t p;
static lqg_arc_state_t x;
static lqg_arc_inputs_t u;
static lqg_arc_outputs_t y;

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
    p.x_max = 0x1.3333333333333p-2;
    p.a_max = 0x1.2c00000000000p+8;
    p.K1 = 0x1.1454000000000p+16;
    p.K2 = -0x1.2a00000000000p+10;
    p.K3 = 0x1.30c0000000000p+12;
    p.K4 = 0x1.7b38000000000p+15;
    p.Phi11 = 0x1.f1aee3eb5e001p-4;
    p.Phi12 = 0x1.79217ff60dd15p-8;
    p.Phi13 = 0x1.42f5a2c61240cp-4;
    p.Phi14 = -0x1.38dbd053650dep-9;
    p.Phi21 = -0x1.649313b5fc711p-1;
    p.Phi22 = 0x1.fccb8e9693580p-1;
    p.Phi23 = -0x1.322628f54d395p-2;
    p.Phi24 = 0x1.29ce24636864ep-7;
    p.Phi31 = -0x1.4ee436ab8bc11p-13;
    p.Phi32 = -0x1.5ecdf28670919p-16;
    p.Phi33 = 0x1.fc0dcf32e81f5p-1;
    p.Phi34 = 0x1.69b41bcc373f5p-16;
    p.Phi41 = 0x1.407822b2ea8c6p-1;
    p.Phi42 = -0x1.3216cfde9d2afp-8;
    p.Phi43 = -0x1.22079e9b4b440p-4;
    p.Phi44 = 0x1.008b8149a3c3bp+0;
    p.GF1 = 0x1.2a17049468e57p-18;
    p.GF2 = -0x1.1c20d6f1f54a3p-16;
    p.GF3 = -0x1.bb1ebf7e32b1cp-22;
    p.GF4 = -0x1.09e44a7427568p-18;
    p.Ld11 = 0x1.7af40842d5cbcp-16;
    p.Ld12 = 0x1.8cf4e850ff556p-13;
    p.Ld13 = 0x1.a8a4dacf538f7p-15;
    p.Ld21 = -0x1.c5adfc8b0b40bp-10;
    p.Ld22 = 0x1.6ded6fda4a706p-12;
    p.Ld23 = 0x1.80c9983cc38efp-8;
    p.Ld31 = 0x1.8de43e49c48a3p-12;
    p.Ld32 = 0x1.14b3ac64d2b14p-25;
    p.Ld33 = 0x1.ee548fe74e449p-14;
    p.Ld41 = 0x1.df462b09e2367p-12;
    p.Ld42 = -0x1.1af22e1f0be1dp-13;
    p.Ld43 = 0x1.9a365a2b630a0p-12;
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
    p.c1 = 0x1.1800000000000p+7;
    p.eps11 = 0x1.d4c0000000000p+13;
    p.eps12 = 0x1.d4c0000000000p+13;
    p.d_M = 0x1.9000000000000p+5;
    p.theta_1m = 0x1.ccccccccccccdp-1;
    p.theta_1M = 0x1.199999999999ap+0;
    p.a_f = 0x1.f000000000000p+5;
    p.gamma_1 = 0x1.999999999999ap-5;
    p.pi_delta = 0x1.999999999999ap-5;
    p.kappa = 0x1.0000000000000p-1;
    p.T = 0x1.a36e2eb1c432dp-13;
    p.adapt = 0U;
    p.Pi_1 = 0x1.999999999999cp-3;
    p.theta_hat0 = 0x1.199999999999ap+0;
    p.d.d0 = -0x1.93d07afd4af6bp-7;
    p.d.d1 = 0x1.999999999999ap-5;
    p.d.d2 = 0x1.de869a6077c5dp-8;
    p.d.d3 = 0x0.0p+0;
    p.d.d4 = 0x1.59be433a72a03p+18;
    p.d.d5 = 0x1.47ae147ae147fp-5;
    p.d.d6 = 0x1.5555555555555p-3;
    p.d.d7 = 0x1.372b3c816729cp+20;
    p.d.d8 = 0x1.a4b37a65b0bd8p-8;
    p.d.d9 = -0x1.0624dd2f1a9fcp-10;
    p.d.d10 = 0x1.f9b0be140ad42p-1;
    p.d.d11 = 0x0.0p+0;
    p.d.sealed = 1296126531U;
}

static void inputs_in_box(void)
{
    u.stroke = Frama_C_double_interval(-0x1.3333333333333p-2, 0x1.3333333333333p-2);
    u.acc_w = Frama_C_double_interval(-0x1.2c00000000000p+8, 0x1.2c00000000000p+8);
    u.acc_c = Frama_C_double_interval(-0x1.2c00000000000p+8, 0x1.2c00000000000p+8);
    u.F = Frama_C_double_interval(-0x1.d4c0000000000p+13, 0x1.d4c0000000000p+13);
    u.v_rel = Frama_C_double_interval(-0x1.8000000000000p+1, 0x1.8000000000000p+1);
}

static void state_in_box(void)
{
    x.X_hat1 = Frama_C_double_interval(-0x1.5ca41c52702c9p+1, 0x1.5ca41c52702c9p+1);
    x.X_hat2 = Frama_C_double_interval(-0x1.0212f24c1f4a8p+9, 0x1.0212f24c1f4a8p+9);
    x.X_hat3 = Frama_C_double_interval(-0x1.5b2c350d8909cp+2, 0x1.5b2c350d8909cp+2);
    x.X_hat4 = Frama_C_double_interval(-0x1.8fbeb9439ee44p+8, 0x1.8fbeb9439ee44p+8);
    x.x_f = Frama_C_double_interval(-0x1.34ceb05113684p+24, 0x1.34ceb05113684p+24);
    x.theta_hat = Frama_C_double_interval(0x1.199999999999ap+0, 0x1.199999999999ap+0);
}

/* case 1: stroke: plus_inf */
static void case_1(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.stroke = special(1, 0x1.3333333333334p-2);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_stroke_plus_inf: (fb & 1U) != 0; */
    }
    /*@ assert g_stroke_plus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_stroke_plus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_stroke_plus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_stroke_plus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_stroke_plus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_stroke_plus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_stroke_plus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_stroke_plus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_stroke_plus_inf_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_stroke_plus_inf_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_stroke_plus_inf_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_stroke_plus_inf_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_stroke_plus_inf_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_stroke_plus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_stroke_plus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_stroke_plus_inf_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_stroke_plus_inf_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_stroke_plus_inf_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_stroke_plus_inf_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_stroke_plus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_stroke_plus_inf_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_stroke_plus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 2: stroke: minus_inf */
static void case_2(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.stroke = special(2, 0x1.3333333333334p-2);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_stroke_minus_inf: (fb & 1U) != 0; */
    }
    /*@ assert g_stroke_minus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_stroke_minus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_stroke_minus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_stroke_minus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_stroke_minus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_stroke_minus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_stroke_minus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_stroke_minus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_stroke_minus_inf_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_stroke_minus_inf_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_stroke_minus_inf_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_stroke_minus_inf_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_stroke_minus_inf_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_stroke_minus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_stroke_minus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_stroke_minus_inf_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_stroke_minus_inf_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_stroke_minus_inf_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_stroke_minus_inf_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_stroke_minus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_stroke_minus_inf_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_stroke_minus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 3: stroke: above */
static void case_3(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.stroke = special(3, 0x1.3333333333334p-2);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_stroke_above: (fb & 1U) != 0; */
    }
    /*@ assert g_stroke_above_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_stroke_above_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_stroke_above_out_u: \is_finite(y.u); */
    /*@ assert g_stroke_above_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_stroke_above_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_stroke_above_out_z1: \is_finite(y.z1); */
    /*@ assert g_stroke_above_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_stroke_above_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_stroke_above_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_stroke_above_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_stroke_above_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_stroke_above_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_stroke_above_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_stroke_above_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_stroke_above_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_stroke_above_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_stroke_above_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_stroke_above_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_stroke_above_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_stroke_above_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_stroke_above_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_stroke_above_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 4: stroke: below */
static void case_4(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.stroke = special(4, 0x1.3333333333334p-2);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_stroke_below: (fb & 1U) != 0; */
    }
    /*@ assert g_stroke_below_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_stroke_below_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_stroke_below_out_u: \is_finite(y.u); */
    /*@ assert g_stroke_below_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_stroke_below_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_stroke_below_out_z1: \is_finite(y.z1); */
    /*@ assert g_stroke_below_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_stroke_below_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_stroke_below_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_stroke_below_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_stroke_below_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_stroke_below_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_stroke_below_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_stroke_below_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_stroke_below_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_stroke_below_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_stroke_below_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_stroke_below_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_stroke_below_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_stroke_below_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_stroke_below_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_stroke_below_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 5: acc_w: plus_inf */
static void case_5(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.acc_w = special(1, 0x1.2c00000000001p+8);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_acc_w_plus_inf: (fb & 2U) != 0; */
    }
    /*@ assert g_acc_w_plus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_acc_w_plus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_acc_w_plus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_acc_w_plus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_acc_w_plus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_acc_w_plus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_acc_w_plus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_acc_w_plus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_acc_w_plus_inf_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_acc_w_plus_inf_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_acc_w_plus_inf_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_acc_w_plus_inf_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_acc_w_plus_inf_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_acc_w_plus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_acc_w_plus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_acc_w_plus_inf_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_acc_w_plus_inf_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_acc_w_plus_inf_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_acc_w_plus_inf_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_acc_w_plus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_acc_w_plus_inf_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_acc_w_plus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 6: acc_w: minus_inf */
static void case_6(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.acc_w = special(2, 0x1.2c00000000001p+8);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_acc_w_minus_inf: (fb & 2U) != 0; */
    }
    /*@ assert g_acc_w_minus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_acc_w_minus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_acc_w_minus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_acc_w_minus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_acc_w_minus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_acc_w_minus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_acc_w_minus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_acc_w_minus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_acc_w_minus_inf_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_acc_w_minus_inf_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_acc_w_minus_inf_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_acc_w_minus_inf_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_acc_w_minus_inf_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_acc_w_minus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_acc_w_minus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_acc_w_minus_inf_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_acc_w_minus_inf_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_acc_w_minus_inf_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_acc_w_minus_inf_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_acc_w_minus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_acc_w_minus_inf_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_acc_w_minus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 7: acc_w: above */
static void case_7(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.acc_w = special(3, 0x1.2c00000000001p+8);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_acc_w_above: (fb & 2U) != 0; */
    }
    /*@ assert g_acc_w_above_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_acc_w_above_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_acc_w_above_out_u: \is_finite(y.u); */
    /*@ assert g_acc_w_above_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_acc_w_above_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_acc_w_above_out_z1: \is_finite(y.z1); */
    /*@ assert g_acc_w_above_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_acc_w_above_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_acc_w_above_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_acc_w_above_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_acc_w_above_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_acc_w_above_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_acc_w_above_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_acc_w_above_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_acc_w_above_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_acc_w_above_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_acc_w_above_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_acc_w_above_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_acc_w_above_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_acc_w_above_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_acc_w_above_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_acc_w_above_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 8: acc_w: below */
static void case_8(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.acc_w = special(4, 0x1.2c00000000001p+8);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_acc_w_below: (fb & 2U) != 0; */
    }
    /*@ assert g_acc_w_below_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_acc_w_below_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_acc_w_below_out_u: \is_finite(y.u); */
    /*@ assert g_acc_w_below_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_acc_w_below_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_acc_w_below_out_z1: \is_finite(y.z1); */
    /*@ assert g_acc_w_below_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_acc_w_below_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_acc_w_below_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_acc_w_below_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_acc_w_below_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_acc_w_below_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_acc_w_below_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_acc_w_below_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_acc_w_below_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_acc_w_below_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_acc_w_below_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_acc_w_below_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_acc_w_below_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_acc_w_below_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_acc_w_below_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_acc_w_below_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 9: acc_c: plus_inf */
static void case_9(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.acc_c = special(1, 0x1.2c00000000001p+8);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_acc_c_plus_inf: (fb & 4U) != 0; */
    }
    /*@ assert g_acc_c_plus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_acc_c_plus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_acc_c_plus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_acc_c_plus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_acc_c_plus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_acc_c_plus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_acc_c_plus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_acc_c_plus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_acc_c_plus_inf_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_acc_c_plus_inf_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_acc_c_plus_inf_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_acc_c_plus_inf_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_acc_c_plus_inf_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_acc_c_plus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_acc_c_plus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_acc_c_plus_inf_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_acc_c_plus_inf_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_acc_c_plus_inf_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_acc_c_plus_inf_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_acc_c_plus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_acc_c_plus_inf_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_acc_c_plus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 10: acc_c: minus_inf */
static void case_10(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.acc_c = special(2, 0x1.2c00000000001p+8);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_acc_c_minus_inf: (fb & 4U) != 0; */
    }
    /*@ assert g_acc_c_minus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_acc_c_minus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_acc_c_minus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_acc_c_minus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_acc_c_minus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_acc_c_minus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_acc_c_minus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_acc_c_minus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_acc_c_minus_inf_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_acc_c_minus_inf_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_acc_c_minus_inf_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_acc_c_minus_inf_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_acc_c_minus_inf_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_acc_c_minus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_acc_c_minus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_acc_c_minus_inf_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_acc_c_minus_inf_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_acc_c_minus_inf_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_acc_c_minus_inf_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_acc_c_minus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_acc_c_minus_inf_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_acc_c_minus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 11: acc_c: above */
static void case_11(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.acc_c = special(3, 0x1.2c00000000001p+8);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_acc_c_above: (fb & 4U) != 0; */
    }
    /*@ assert g_acc_c_above_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_acc_c_above_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_acc_c_above_out_u: \is_finite(y.u); */
    /*@ assert g_acc_c_above_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_acc_c_above_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_acc_c_above_out_z1: \is_finite(y.z1); */
    /*@ assert g_acc_c_above_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_acc_c_above_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_acc_c_above_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_acc_c_above_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_acc_c_above_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_acc_c_above_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_acc_c_above_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_acc_c_above_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_acc_c_above_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_acc_c_above_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_acc_c_above_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_acc_c_above_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_acc_c_above_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_acc_c_above_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_acc_c_above_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_acc_c_above_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 12: acc_c: below */
static void case_12(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.acc_c = special(4, 0x1.2c00000000001p+8);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_acc_c_below: (fb & 4U) != 0; */
    }
    /*@ assert g_acc_c_below_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_acc_c_below_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_acc_c_below_out_u: \is_finite(y.u); */
    /*@ assert g_acc_c_below_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_acc_c_below_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_acc_c_below_out_z1: \is_finite(y.z1); */
    /*@ assert g_acc_c_below_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_acc_c_below_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_acc_c_below_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_acc_c_below_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_acc_c_below_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_acc_c_below_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_acc_c_below_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_acc_c_below_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_acc_c_below_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_acc_c_below_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_acc_c_below_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_acc_c_below_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_acc_c_below_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_acc_c_below_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_acc_c_below_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_acc_c_below_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 13: F: plus_inf */
static void case_13(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F = special(1, 0x1.d4c0000000001p+13);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_plus_inf: (fb & 8U) != 0; */
    }
    /*@ assert g_F_plus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_plus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_plus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_F_plus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_plus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_plus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_plus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_plus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_plus_inf_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_F_plus_inf_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_F_plus_inf_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_F_plus_inf_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_F_plus_inf_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_F_plus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_plus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_plus_inf_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_F_plus_inf_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_F_plus_inf_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_F_plus_inf_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_F_plus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_plus_inf_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_F_plus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 14: F: minus_inf */
static void case_14(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F = special(2, 0x1.d4c0000000001p+13);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_minus_inf: (fb & 8U) != 0; */
    }
    /*@ assert g_F_minus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_minus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_minus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_F_minus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_minus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_minus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_minus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_minus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_minus_inf_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_F_minus_inf_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_F_minus_inf_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_F_minus_inf_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_F_minus_inf_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_F_minus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_minus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_minus_inf_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_F_minus_inf_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_F_minus_inf_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_F_minus_inf_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_F_minus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_minus_inf_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_F_minus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 15: F: above */
static void case_15(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F = special(3, 0x1.d4c0000000001p+13);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_above: (fb & 8U) != 0; */
    }
    /*@ assert g_F_above_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_above_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_above_out_u: \is_finite(y.u); */
    /*@ assert g_F_above_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_above_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_above_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_above_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_above_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_above_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_F_above_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_F_above_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_F_above_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_F_above_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_F_above_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_above_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_above_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_F_above_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_F_above_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_F_above_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_F_above_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_above_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_F_above_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 16: F: below */
static void case_16(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F = special(4, 0x1.d4c0000000001p+13);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_below: (fb & 8U) != 0; */
    }
    /*@ assert g_F_below_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_below_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_below_out_u: \is_finite(y.u); */
    /*@ assert g_F_below_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_below_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_F_below_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_below_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_F_below_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_F_below_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_F_below_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_F_below_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_F_below_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_F_below_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_F_below_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_below_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_below_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_F_below_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_F_below_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_F_below_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_F_below_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_below_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_F_below_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 17: v_rel: plus_inf */
static void case_17(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.v_rel = special(1, 0x1.8000000000001p+1);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_v_rel_plus_inf: (fb & 16U) != 0; */
    }
    /*@ assert g_v_rel_plus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_v_rel_plus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_v_rel_plus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_v_rel_plus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_v_rel_plus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_v_rel_plus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_v_rel_plus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_v_rel_plus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_v_rel_plus_inf_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_v_rel_plus_inf_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_v_rel_plus_inf_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_v_rel_plus_inf_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_v_rel_plus_inf_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_v_rel_plus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_v_rel_plus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_v_rel_plus_inf_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_v_rel_plus_inf_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_v_rel_plus_inf_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_v_rel_plus_inf_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_v_rel_plus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_v_rel_plus_inf_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_v_rel_plus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 18: v_rel: minus_inf */
static void case_18(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.v_rel = special(2, 0x1.8000000000001p+1);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_v_rel_minus_inf: (fb & 16U) != 0; */
    }
    /*@ assert g_v_rel_minus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_v_rel_minus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_v_rel_minus_inf_out_u: \is_finite(y.u); */
    /*@ assert g_v_rel_minus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_v_rel_minus_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_v_rel_minus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_v_rel_minus_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_v_rel_minus_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_v_rel_minus_inf_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_v_rel_minus_inf_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_v_rel_minus_inf_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_v_rel_minus_inf_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_v_rel_minus_inf_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_v_rel_minus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_v_rel_minus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_v_rel_minus_inf_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_v_rel_minus_inf_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_v_rel_minus_inf_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_v_rel_minus_inf_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_v_rel_minus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_v_rel_minus_inf_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_v_rel_minus_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 19: v_rel: above */
static void case_19(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.v_rel = special(3, 0x1.8000000000001p+1);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_v_rel_above: (fb & 16U) != 0; */
    }
    /*@ assert g_v_rel_above_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_v_rel_above_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_v_rel_above_out_u: \is_finite(y.u); */
    /*@ assert g_v_rel_above_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_v_rel_above_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_v_rel_above_out_z1: \is_finite(y.z1); */
    /*@ assert g_v_rel_above_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_v_rel_above_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_v_rel_above_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_v_rel_above_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_v_rel_above_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_v_rel_above_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_v_rel_above_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_v_rel_above_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_v_rel_above_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_v_rel_above_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_v_rel_above_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_v_rel_above_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_v_rel_above_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_v_rel_above_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_v_rel_above_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_v_rel_above_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 20: v_rel: below */
static void case_20(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.v_rel = special(4, 0x1.8000000000001p+1);
    lqg_arc_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_v_rel_below: (fb & 16U) != 0; */
    }
    /*@ assert g_v_rel_below_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_v_rel_below_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_v_rel_below_out_u: \is_finite(y.u); */
    /*@ assert g_v_rel_below_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_v_rel_below_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_v_rel_below_out_z1: \is_finite(y.z1); */
    /*@ assert g_v_rel_below_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_v_rel_below_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_v_rel_below_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_v_rel_below_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_v_rel_below_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_v_rel_below_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_v_rel_below_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_v_rel_below_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_v_rel_below_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_v_rel_below_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_v_rel_below_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_v_rel_below_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_v_rel_below_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_v_rel_below_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_v_rel_below_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_v_rel_below_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

/* case 21: every input +inf */
static void case_21(void)
{
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.stroke = special(1, 0.0);
    u.acc_w = special(1, 0.0);
    u.acc_c = special(1, 0.0);
    u.F = special(1, 0.0);
    u.v_rel = special(1, 0.0);
    lqg_arc_step(&p, &x, &u, &y);
    /*@ assert g_all_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_all_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_all_inf_out_u: \is_finite(y.u); */
    /*@ assert g_all_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_all_inf_out_dF_df: \is_finite(y.dF_df); */
    /*@ assert g_all_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_all_inf_out_theta_hat: \is_finite(y.theta_hat); */
    /*@ assert g_all_inf_out_theta_hat_pi: \is_finite(y.theta_hat_pi); */
    /*@ assert g_all_inf_out_F_d: \is_finite(y.F_d); */
    /*@ assert g_all_inf_out_X_hat1: \is_finite(y.X_hat1); */
    /*@ assert g_all_inf_out_X_hat2: \is_finite(y.X_hat2); */
    /*@ assert g_all_inf_out_X_hat3: \is_finite(y.X_hat3); */
    /*@ assert g_all_inf_out_X_hat4: \is_finite(y.X_hat4); */
    /*@ assert g_all_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_all_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_all_inf_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert g_all_inf_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert g_all_inf_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert g_all_inf_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert g_all_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_all_inf_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert g_all_inf_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

int main(void)
{
    {
        lqg_arc_params_t q;
        lqg_arc_state_t xq;
        lqg_arc_init(&q, &xq);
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
    case_18();
    case_19();
    case_20();
    case_21();
    return 0;
}
