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

/* case 1: F_d: plus_inf */
static void case_1(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_d = special(1, 0x1.d4c0000000001p+13);
    pd_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_d_plus_inf: (fb & 1U) != 0; */
    }
    /*@ assert g_F_d_plus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_d_plus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_d_plus_inf_out_e: \is_finite(y.e); */
    /*@ assert g_F_d_plus_inf_out_de: \is_finite(y.de); */
    /*@ assert g_F_d_plus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_d_plus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_d_plus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_d_plus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_d_plus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_d_plus_inf_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_d_plus_inf_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

/* case 2: F_d: minus_inf */
static void case_2(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_d = special(2, 0x1.d4c0000000001p+13);
    pd_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_d_minus_inf: (fb & 1U) != 0; */
    }
    /*@ assert g_F_d_minus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_d_minus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_d_minus_inf_out_e: \is_finite(y.e); */
    /*@ assert g_F_d_minus_inf_out_de: \is_finite(y.de); */
    /*@ assert g_F_d_minus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_d_minus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_d_minus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_d_minus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_d_minus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_d_minus_inf_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_d_minus_inf_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

/* case 3: F_d: above */
static void case_3(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_d = special(3, 0x1.d4c0000000001p+13);
    pd_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_d_above: (fb & 1U) != 0; */
    }
    /*@ assert g_F_d_above_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_d_above_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_d_above_out_e: \is_finite(y.e); */
    /*@ assert g_F_d_above_out_de: \is_finite(y.de); */
    /*@ assert g_F_d_above_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_d_above_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_d_above_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_d_above_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_d_above_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_d_above_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_d_above_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

/* case 4: F_d: below */
static void case_4(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_d = special(4, 0x1.d4c0000000001p+13);
    pd_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_d_below: (fb & 1U) != 0; */
    }
    /*@ assert g_F_d_below_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_d_below_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_d_below_out_e: \is_finite(y.e); */
    /*@ assert g_F_d_below_out_de: \is_finite(y.de); */
    /*@ assert g_F_d_below_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_d_below_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_d_below_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_d_below_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_d_below_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_d_below_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_d_below_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

/* case 5: F: plus_inf */
static void case_5(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F = special(1, 0x1.d4c0000000001p+13);
    pd_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_plus_inf: (fb & 2U) != 0; */
    }
    /*@ assert g_F_plus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_plus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_plus_inf_out_e: \is_finite(y.e); */
    /*@ assert g_F_plus_inf_out_de: \is_finite(y.de); */
    /*@ assert g_F_plus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_plus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_plus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_plus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_plus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_plus_inf_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_plus_inf_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

/* case 6: F: minus_inf */
static void case_6(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F = special(2, 0x1.d4c0000000001p+13);
    pd_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_minus_inf: (fb & 2U) != 0; */
    }
    /*@ assert g_F_minus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_minus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_minus_inf_out_e: \is_finite(y.e); */
    /*@ assert g_F_minus_inf_out_de: \is_finite(y.de); */
    /*@ assert g_F_minus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_minus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_minus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_minus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_minus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_minus_inf_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_minus_inf_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

/* case 7: F: above */
static void case_7(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F = special(3, 0x1.d4c0000000001p+13);
    pd_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_above: (fb & 2U) != 0; */
    }
    /*@ assert g_F_above_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_above_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_above_out_e: \is_finite(y.e); */
    /*@ assert g_F_above_out_de: \is_finite(y.de); */
    /*@ assert g_F_above_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_above_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_above_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_above_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_above_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_above_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_above_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

/* case 8: F: below */
static void case_8(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F = special(4, 0x1.d4c0000000001p+13);
    pd_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_F_below: (fb & 2U) != 0; */
    }
    /*@ assert g_F_below_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_F_below_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_F_below_out_e: \is_finite(y.e); */
    /*@ assert g_F_below_out_de: \is_finite(y.de); */
    /*@ assert g_F_below_out_z1: \is_finite(y.z1); */
    /*@ assert g_F_below_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_F_below_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_F_below_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_F_below_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_F_below_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_F_below_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

/* case 9: v_rel: plus_inf */
static void case_9(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.v_rel = special(1, 0x1.8000000000001p+1);
    pd_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_v_rel_plus_inf: (fb & 4U) != 0; */
    }
    /*@ assert g_v_rel_plus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_v_rel_plus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_v_rel_plus_inf_out_e: \is_finite(y.e); */
    /*@ assert g_v_rel_plus_inf_out_de: \is_finite(y.de); */
    /*@ assert g_v_rel_plus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_v_rel_plus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_v_rel_plus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_v_rel_plus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_v_rel_plus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_v_rel_plus_inf_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_v_rel_plus_inf_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

/* case 10: v_rel: minus_inf */
static void case_10(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.v_rel = special(2, 0x1.8000000000001p+1);
    pd_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_v_rel_minus_inf: (fb & 4U) != 0; */
    }
    /*@ assert g_v_rel_minus_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_v_rel_minus_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_v_rel_minus_inf_out_e: \is_finite(y.e); */
    /*@ assert g_v_rel_minus_inf_out_de: \is_finite(y.de); */
    /*@ assert g_v_rel_minus_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_v_rel_minus_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_v_rel_minus_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_v_rel_minus_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_v_rel_minus_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_v_rel_minus_inf_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_v_rel_minus_inf_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

/* case 11: v_rel: above */
static void case_11(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.v_rel = special(3, 0x1.8000000000001p+1);
    pd_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_v_rel_above: (fb & 4U) != 0; */
    }
    /*@ assert g_v_rel_above_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_v_rel_above_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_v_rel_above_out_e: \is_finite(y.e); */
    /*@ assert g_v_rel_above_out_de: \is_finite(y.de); */
    /*@ assert g_v_rel_above_out_z1: \is_finite(y.z1); */
    /*@ assert g_v_rel_above_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_v_rel_above_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_v_rel_above_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_v_rel_above_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_v_rel_above_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_v_rel_above_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

/* case 12: v_rel: below */
static void case_12(void)
{
    inputs_in_box();
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.v_rel = special(4, 0x1.8000000000001p+1);
    pd_step(&p, &x, &u, &y);
    {
        uint32_t fb = y.fault;
        /*@ assert g_fault_v_rel_below: (fb & 4U) != 0; */
    }
    /*@ assert g_v_rel_below_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_v_rel_below_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_v_rel_below_out_e: \is_finite(y.e); */
    /*@ assert g_v_rel_below_out_de: \is_finite(y.de); */
    /*@ assert g_v_rel_below_out_z1: \is_finite(y.z1); */
    /*@ assert g_v_rel_below_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_v_rel_below_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_v_rel_below_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_v_rel_below_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_v_rel_below_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_v_rel_below_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
}

/* case 13: every input +inf */
static void case_13(void)
{
    state_in_box();
    x.started = Frama_C_interval(0, 1) ? 1U : 0U;
    u.F_d = special(1, 0.0);
    u.F = special(1, 0.0);
    u.v_rel = special(1, 0.0);
    pd_step(&p, &x, &u, &y);
    /*@ assert g_all_inf_out_x_sp: \is_finite(y.x_sp); */
    /*@ assert g_all_inf_out_i_sv: \is_finite(y.i_sv); */
    /*@ assert g_all_inf_out_e: \is_finite(y.e); */
    /*@ assert g_all_inf_out_de: \is_finite(y.de); */
    /*@ assert g_all_inf_out_z1: \is_finite(y.z1); */
    /*@ assert g_all_inf_out_F_df: \is_finite(y.F_df); */
    /*@ assert g_all_inf_hold_x_sp: y.x_sp == 0x0.0p+0; */
    /*@ assert g_all_inf_hold_i_sv: y.i_sv == 0x0.0p+0; */
    /*@ assert g_all_inf_box_started: x.started == 0 || x.started == 1; */
    /*@ assert g_all_inf_box_e_prev: \is_finite(x.e_prev) && -0x1.d4c000001421fp+14 <= x.e_prev <= 0x1.d4c000001421fp+14; */
    /*@ assert g_all_inf_box_D: \is_finite(x.D) && -0x1.1e1a30000c49cp+28 <= x.D <= 0x1.1e1a30000c49cp+28; */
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
    return 0;
}
