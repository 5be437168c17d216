/* EVA harness of lq_pd_step (double), written by `marc-codegen evidence`. */
#include <stdint.h>
#include <string.h>
#include "eva_libm.h"
#include "lq_pd.h"
#include "__fc_builtin.h"

static lq_pd_params_t p;
static lq_pd_state_t x;
static lq_pd_inputs_t u;
static lq_pd_outputs_t y;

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
    u.X1 = Frama_C_double_interval(-0x1.3333333333333p-2, 0x1.3333333333333p-2);
    u.X2 = Frama_C_double_interval(-0x1.8000000000000p+1, 0x1.8000000000000p+1);
    u.X3 = Frama_C_double_interval(-0x1.3333333333333p-2, 0x1.3333333333333p-2);
    u.X4 = Frama_C_double_interval(-0x1.8000000000000p+1, 0x1.8000000000000p+1);
}

static void state_in_box(void)
{
    x.e_prev = Frama_C_double_interval(-0x1.6d0066667613ap+17, 0x1.6d0066667613ap+17);
    x.D = Frama_C_double_interval(-0x1.bd8efd001322fp+30, 0x1.bd8efd001322fp+30);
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
    lq_pd_step(&p, &x, &u, &y);
    Frama_C_show_each_started(x.started);
    Frama_C_show_each_e_prev(x.e_prev);
    Frama_C_show_each_D(x.D);
    /*@ assert c1_box_started: x.started == 0 || x.started == 1; */
    /*@ assert c1_box_e_prev: \is_finite(x.e_prev) && -0x1.6d0066667613ap+17 <= x.e_prev <= 0x1.6d0066667613ap+17; */
    /*@ assert c1_box_D: \is_finite(x.D) && -0x1.bd8efd001322fp+30 <= x.D <= 0x1.bd8efd001322fp+30; */
}

int main(void)
{
    {
        lq_pd_params_t q;
        lq_pd_state_t xq;
        lq_pd_init(&q, &xq);
    }
    load_params();
    case_1();
    return 0;
}
