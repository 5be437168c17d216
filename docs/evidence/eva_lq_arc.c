/* EVA harness of lq_arc_step (double), written by `marc-codegen evidence`. */
#include <stdint.h>
#include <string.h>
#include "eva_libm.h"
#include "lq_arc.h"
#include "__fc_builtin.h"

static lq_arc_params_t p;
static lq_arc_state_t x;
static lq_arc_inputs_t u;
static lq_arc_outputs_t y;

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
    u.X1 = Frama_C_double_interval(-0x1.3333333333333p-2, 0x1.3333333333333p-2);
    u.X2 = Frama_C_double_interval(-0x1.8000000000000p+1, 0x1.8000000000000p+1);
    u.X3 = Frama_C_double_interval(-0x1.3333333333333p-2, 0x1.3333333333333p-2);
    u.X4 = Frama_C_double_interval(-0x1.8000000000000p+1, 0x1.8000000000000p+1);
}

static void state_in_box(void)
{
    x.x_f = Frama_C_double_interval(-0x1.4fb4666674d18p+17, 0x1.4fb4666674d18p+17);
    x.theta_hat = Frama_C_double_interval(0x1.199999999999ap+0, 0x1.199999999999ap+0);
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
    lq_arc_step(&p, &x, &u, &y);
    Frama_C_show_each_started(x.started);
    Frama_C_show_each_x_f(x.x_f);
    Frama_C_show_each_theta_hat(x.theta_hat);
    /*@ assert c1_box_started: x.started == 0 || x.started == 1; */
    /*@ assert c1_box_x_f: \is_finite(x.x_f) && -0x1.4fb4666674d18p+17 <= x.x_f <= 0x1.4fb4666674d18p+17; */
    /*@ assert c1_box_theta_hat: \is_finite(x.theta_hat) && 0x1.199999999999ap+0 <= x.theta_hat <= 0x1.199999999999ap+0; */
}

int main(void)
{
    {
        lq_arc_params_t q;
        lq_arc_state_t xq;
        lq_arc_init(&q, &xq);
    }
    load_params();
    case_1();
    return 0;
}
