/* EVA harness of lqg_pd_step (double), written by `marc-codegen evidence`. */
#include <stdint.h>
#include <string.h>
#include "eva_libm.h"
#include "lqg_pd.h"
#include "__fc_builtin.h"

static lqg_pd_params_t p;
static lqg_pd_state_t x;
static lqg_pd_inputs_t u;
static lqg_pd_outputs_t y;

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
    p.kp = 0x1.260b5097d2571p-21;
    p.kd = 0x1.b294fc0b223a3p-29;
    p.tau_d = 0x0.0p+0;
    p.x_sp_max = 0x1.0624dd2f1a9fcp-10;
    p.K_sv = 0x1.013a92a305532p-6;
    p.T = 0x1.a36e2eb1c432dp-13;
    p.d.d0 = 0x1.a36e2eb1c432dp-13;
    p.d.d1 = -0x1.0624dd2f1a9fcp-10;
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
    x.X_hat1 = Frama_C_double_interval(-0x1.4543999da7788p+4, 0x1.4543999da7788p+4);
    x.X_hat2 = Frama_C_double_interval(-0x1.0ae06fc29c707p+9, 0x1.0ae06fc29c707p+9);
    x.X_hat3 = Frama_C_double_interval(-0x1.707a22c095257p+4, 0x1.707a22c095257p+4);
    x.X_hat4 = Frama_C_double_interval(-0x1.a159b3e274423p+8, 0x1.a159b3e274423p+8);
    x.e_prev = Frama_C_double_interval(-0x1.2319e294e75abp+24, 0x1.2319e294e75abp+24);
    x.D = Frama_C_double_interval(-0x1.a2589f6e59f7cp+37, 0x1.a2589f6e59f7cp+37);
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
    lqg_pd_step(&p, &x, &u, &y);
    Frama_C_show_each_X_hat1(x.X_hat1);
    Frama_C_show_each_X_hat2(x.X_hat2);
    Frama_C_show_each_X_hat3(x.X_hat3);
    Frama_C_show_each_X_hat4(x.X_hat4);
    Frama_C_show_each_started(x.started);
    Frama_C_show_each_e_prev(x.e_prev);
    Frama_C_show_each_D(x.D);
    /*@ assert c1_box_X_hat1: \is_finite(x.X_hat1) && -0x1.4543999da7788p+4 <= x.X_hat1 <= 0x1.4543999da7788p+4; */
    /*@ assert c1_box_X_hat2: \is_finite(x.X_hat2) && -0x1.0ae06fc29c707p+9 <= x.X_hat2 <= 0x1.0ae06fc29c707p+9; */
    /*@ assert c1_box_X_hat3: \is_finite(x.X_hat3) && -0x1.707a22c095257p+4 <= x.X_hat3 <= 0x1.707a22c095257p+4; */
    /*@ assert c1_box_X_hat4: \is_finite(x.X_hat4) && -0x1.a159b3e274423p+8 <= x.X_hat4 <= 0x1.a159b3e274423p+8; */
    /*@ assert c1_box_started: x.started == 0 || x.started == 1; */
    /*@ assert c1_box_e_prev: \is_finite(x.e_prev) && -0x1.2319e294e75abp+24 <= x.e_prev <= 0x1.2319e294e75abp+24; */
    /*@ assert c1_box_D: \is_finite(x.D) && -0x1.a2589f6e59f7cp+37 <= x.D <= 0x1.a2589f6e59f7cp+37; */
}

int main(void)
{
    {
        lqg_pd_params_t q;
        lqg_pd_state_t xq;
        lqg_pd_init(&q, &xq);
    }
    load_params();
    case_1();
    return 0;
}
