/*
 * hand_pair.c - the generated CTRL_step and the hand-written CTRL_hand_step on the
 * same inputs (tests/test_hand_step.py, through ctypes), for the controller
 * HAND_CTRL (-DHAND_CTRL=marc -DHAND_H='"marc.h"'; codegen/bench/hand.py).
 *
 * x0 == NULL: one closed trajectory each, from CTRL_init (every step feeds its own
 * next state back); else every row k starts both steps from x0[k].  unsealed != 0
 * zeroes p.d.sealed (a parameter fault).  yg, xg: the generated step's outputs and
 * next states; yh, xh: the hand-written step's.
 */
#include <stddef.h>
#include HAND_H

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define FN(s) CAT(HAND_CTRL, s)

typedef FN(_params_t) params_t;
typedef FN(_state_t) state_t;
typedef FN(_inputs_t) inputs_t;
typedef FN(_outputs_t) outputs_t;

void FN(_hand_step)(const params_t *p, state_t *x, const inputs_t *u_in, outputs_t *y);
void hand_pair(size_t n, const inputs_t *u, const state_t *x0, int unsealed,
               outputs_t *yg, outputs_t *yh, state_t *xg, state_t *xh);

void hand_pair(size_t n, const inputs_t *u, const state_t *x0, int unsealed,
               outputs_t *yg, outputs_t *yh, state_t *xg, state_t *xh)
{
    params_t p;
    state_t a, b;
    size_t k;
    FN(_init)(&p, &a);
    b = a;
    if (unsealed != 0) {
        p.d.sealed = 0U;
    }
    for (k = 0U; k < n; ++k) {
        if (x0 != NULL) {
            a = x0[k];
            b = x0[k];
        }
        FN(_step)(&p, &a, &u[k], &yg[k]);
        FN(_hand_step)(&p, &b, &u[k], &yh[k]);
        xg[k] = a;
        xh[k] = b;
    }
}
