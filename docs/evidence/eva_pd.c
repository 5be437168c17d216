/* EVA harness of pd_step (double), written by `marc-codegen evidence`. */
#include <stdint.h>
#include <string.h>
#include "eva_libm.h"
#include "pd.h"
#include "__fc_builtin.h"

static pd_params_t p;
static pd_state_t x;
static pd_inputs_t u;
static pd_outputs_t y;

static void load_params(void)
{
    p.F_max = 0x1.d4c0000000000p+13;
    p.v_max = 0x1.8000000000000p+1;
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
    u.F_d = Frama_C_double_interval(-0x1.d4c0000000000p+13, 0x1.d4c0000000000p+13);
    u.F = Frama_C_double_interval(-0x1.d4c0000000000p+13, 0x1.d4c0000000000p+13);
    u.v_rel = Frama_C_double_interval(-0x1.8000000000000p+1, 0x1.8000000000000p+1);
}

static void state_in_box(void)
{
    x.e_prev = Frama_C_double_interval(-0x1.d4c000001421fp+14, 0x1.d4c000001421fp+14);
    x.D = Frama_C_double_interval(-0x1.1e1a30000c49cp+28, 0x1.1e1a30000c49cp+28);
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
    pd_step(&p, &x, &u, &y);
    Frama_C_show_each_started(x.started);
    Frama_C_show_each_e_prev(x.e_prev);
    Frama_C_show_each_D(x.D);
    /*@ assert c1_box_started: x.started == 0 || x.started == 1; */
    /*@ assert c1_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert c1_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

int main(void)
{
    {
        pd_params_t q;
        pd_state_t xq;
        pd_init(&q, &xq);
    }
    load_params();
    case_1();
    return 0;
}
