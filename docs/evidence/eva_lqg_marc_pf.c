/* EVA harness of lqg_marc_pf_step (double), written by `marc-codegen evidence`. */
#include <stdint.h>
#include <string.h>
#include "eva_libm.h"
#include "lqg_marc_pf.h"
#include "__fc_builtin.h"

static lqg_marc_pf_params_t p;
static lqg_marc_pf_state_t x;
static lqg_marc_pf_inputs_t u;
static lqg_marc_pf_outputs_t y;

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
    p.d.d0 = -0x1.93d07afd4af6bp-7;
    p.d.d1 = 0x1.999999999999ap-5;
    p.d.d2 = 0x1.de869a6077c5dp-8;
    p.d.d3 = 0x0.0p+0;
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
    u.stroke = Frama_C_double_interval(-0x1.3333333333333p-2, 0x1.3333333333333p-2);
    u.acc_w = Frama_C_double_interval(-0x1.2c00000000000p+8, 0x1.2c00000000000p+8);
    u.acc_c = Frama_C_double_interval(-0x1.2c00000000000p+8, 0x1.2c00000000000p+8);
    u.F = Frama_C_double_interval(-0x1.d4c0000000000p+13, 0x1.d4c0000000000p+13);
    u.v_rel = Frama_C_double_interval(-0x1.8000000000000p+1, 0x1.8000000000000p+1);
    u.F_p = Frama_C_double_interval(-0x1.d4c0000000000p+13, 0x1.d4c0000000000p+13);
}

static void state_in_box(void)
{
    x.X_hat1 = Frama_C_double_interval(-0x1.5ca41c52702c9p+1, 0x1.5ca41c52702c9p+1);
    x.X_hat2 = Frama_C_double_interval(-0x1.0212f24c1f4a8p+9, 0x1.0212f24c1f4a8p+9);
    x.X_hat3 = Frama_C_double_interval(-0x1.5b2c350d8909cp+2, 0x1.5b2c350d8909cp+2);
    x.X_hat4 = Frama_C_double_interval(-0x1.8fbeb9439ee44p+8, 0x1.8fbeb9439ee44p+8);
    x.x_f = Frama_C_double_interval(-0x1.34ceb05113684p+24, 0x1.34ceb05113684p+24);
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
    x.Omega_0 = Frama_C_double_interval(-0x1.0c86b6629f755p+29, 0x1.0c86b6629f755p+29);
    x.x_m = Frama_C_double_interval(-0x1.0a8f0ddf45fc0p-10, 0x1.0a8f0ddf45fc0p-10);
    x.R_hat = Frama_C_double_interval(0x0.0p+0, 0x1.566d2f21d6654p+58);
    x.y_f = Frama_C_double_interval(-0x1.20e38bb8eda98p+29, 0x1.20e38bb8eda98p+29);
    x.Om_f = Frama_C_double_interval(-0x1.502a7027641fep+15, 0x1.502a7027641fep+15);
    x.Ot_f = Frama_C_double_interval(-0x1.cac97e520477cp+22, 0x1.cac97e520477cp+22);
    x.zf_f = Frama_C_double_interval(-0x1.80000000107e2p+1, 0x1.80000000107e2p+1);
}

/* case 1: the whole box */
static void case_1(void)
{
    inputs_in_box();
    state_in_box();
    {
        int f_started = Frama_C_interval(0, 1);
        /*@ split f_started; */
        x.started = f_started ? 1U : 0U;
    }
    lqg_marc_pf_step(&p, &x, &u, &y);
    Frama_C_show_each_X_hat1(x.X_hat1);
    Frama_C_show_each_X_hat2(x.X_hat2);
    Frama_C_show_each_X_hat3(x.X_hat3);
    Frama_C_show_each_X_hat4(x.X_hat4);
    Frama_C_show_each_started(x.started);
    Frama_C_show_each_x_f(x.x_f);
    Frama_C_show_each_theta_hat(x.theta_hat);
    Frama_C_show_each_k_f_hat(x.k_f_hat);
    Frama_C_show_each_mu_hat(x.mu_hat);
    Frama_C_show_each_P11(x.P11);
    Frama_C_show_each_P12(x.P12);
    Frama_C_show_each_P13(x.P13);
    Frama_C_show_each_P22(x.P22);
    Frama_C_show_each_P23(x.P23);
    Frama_C_show_each_P33(x.P33);
    Frama_C_show_each_Omega(x.Omega);
    Frama_C_show_each_Omega_t(x.Omega_t);
    Frama_C_show_each_Omega_0(x.Omega_0);
    Frama_C_show_each_x_m(x.x_m);
    Frama_C_show_each_R_hat(x.R_hat);
    Frama_C_show_each_y_f(x.y_f);
    Frama_C_show_each_Om_f(x.Om_f);
    Frama_C_show_each_Ot_f(x.Ot_f);
    Frama_C_show_each_zf_f(x.zf_f);
    /*@ assert c1_box_X_hat1: \is_finite(x.X_hat1) && -0x1.5ca41c52702c9p+1 <= x.X_hat1 <= 0x1.5ca41c52702c9p+1; */
    /*@ assert c1_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0212f24c1f4a8p+9 <= x.X_hat2 <= 0x1.0212f24c1f4a8p+9; */
    /*@ assert c1_box_X_hat3: \is_finite(x.X_hat3) && -0x1.5b2c350d8909cp+2 <= x.X_hat3 <= 0x1.5b2c350d8909cp+2; */
    /*@ assert c1_box_X_hat4: \is_finite(x.X_hat4) && -0x1.8fbeb9439ee44p+8 <= x.X_hat4 <= 0x1.8fbeb9439ee44p+8; */
    /*@ assert c1_box_started: x.started == 0 || x.started == 1; */
    /*@ assert c1_box_x_f: \is_finite(x.x_f) && -0x1.34ceb05113684p+24 <= x.x_f <= 0x1.34ceb05113684p+24; */
    /*@ assert c1_box_theta_hat: \is_finite(x.theta_hat) && 0x1.9999999988020p-5 <= x.theta_hat <= 0x1.0666666671ab8p+1; */
    /*@ assert c1_box_k_f_hat: \is_finite(x.k_f_hat) && 0x0.0p+0 <= x.k_f_hat <= 0x1.d4c000001421fp+14; */
    /*@ assert c1_box_mu_hat: \is_finite(x.mu_hat) && -0x1.72cd7cf604d14p-9 <= x.mu_hat <= 0x1.72cd7cf604d14p-9; */
    /*@ assert c1_box_P11: \is_finite(x.P11) && 0x0.0p+0 <= x.P11 <= 0x1.340da740e637dp-2; */
    /*@ assert c1_box_P12: \is_finite(x.P12) && -0x1.ca3a4b557c966p-12 <= x.P12 <= 0x1.ca3a4b557c966p-12; */
    /*@ assert c1_box_P13: \is_finite(x.P13) && -0x1.28e000000cc03p+12 <= x.P13 <= 0x1.28e000000cc03p+12; */
    /*@ assert c1_box_P22: \is_finite(x.P22) && 0x0.0p+0 <= x.P22 <= 0x1.54ce3f66f77d9p-21; */
    /*@ assert c1_box_P23: \is_finite(x.P23) && -0x1.b9999999ac911p+2 <= x.P23 <= 0x1.b9999999ac911p+2; */
    /*@ assert c1_box_P33: \is_finite(x.P33) && 0x0.0p+0 <= x.P33 <= 0x1.1e1a30000c49cp+26; */
    /*@ assert c1_box_Omega: \is_finite(x.Omega) && -0x1.a01e9f1980152p+14 <= x.Omega <= 0x1.a01e9f1980152p+14; */
    /*@ assert c1_box_Omega_t: \is_finite(x.Omega_t) && -0x1.b7fdcfdcc32e4p+22 <= x.Omega_t <= 0x1.b7fdcfdcc32e4p+22; */
    /*@ assert c1_box_Omega_0: \is_finite(x.Omega_0) && -0x1.0c86b6629f755p+29 <= x.Omega_0 <= 0x1.0c86b6629f755p+29; */
    /*@ assert c1_box_x_m: \is_finite(x.x_m) && -0x1.0a8f0ddf45fc0p-10 <= x.x_m <= 0x1.0a8f0ddf45fc0p-10; */
    /*@ assert c1_box_R_hat: \is_finite(x.R_hat) && 0x0.0p+0 <= x.R_hat <= 0x1.566d2f21d6654p+58; */
    /*@ assert c1_box_y_f: \is_finite(x.y_f) && -0x1.20e38bb8eda98p+29 <= x.y_f <= 0x1.20e38bb8eda98p+29; */
    /*@ assert c1_box_Om_f: \is_finite(x.Om_f) && -0x1.502a7027641fep+15 <= x.Om_f <= 0x1.502a7027641fep+15; */
    /*@ assert c1_box_Ot_f: \is_finite(x.Ot_f) && -0x1.cac97e520477cp+22 <= x.Ot_f <= 0x1.cac97e520477cp+22; */
    /*@ assert c1_box_zf_f: \is_finite(x.zf_f) && -0x1.80000000107e2p+1 <= x.zf_f <= 0x1.80000000107e2p+1; */
}

int main(void)
{
    {
        lqg_marc_pf_params_t q;
        lqg_marc_pf_state_t xq;
        lqg_marc_pf_init(&q, &xq);
    }
    load_params();
    case_1();
    return 0;
}
