/*
 * hand_pair.c - the generated marc_step and the hand-written marc_hand_step on the
 * same inputs (tests/test_hand_step.py, through ctypes).
 *
 * x0 == NULL: one closed trajectory each, from marc_init (every step feeds its own
 * next state back); else every row k starts both steps from x0[k].  unsealed != 0
 * zeroes p.d.sealed (a parameter fault).  yg, xg: the generated step's outputs and
 * next states; yh, xh: the hand-written step's.
 */
#include <stddef.h>
#include "marc.h"

void marc_hand_step(const marc_params_t *p, marc_state_t *x, const marc_inputs_t *u_in,
                    marc_outputs_t *y);
void hand_pair(size_t n, const marc_inputs_t *u, const marc_state_t *x0, int unsealed,
               marc_outputs_t *yg, marc_outputs_t *yh, marc_state_t *xg, marc_state_t *xh);

void hand_pair(size_t n, const marc_inputs_t *u, const marc_state_t *x0, int unsealed,
               marc_outputs_t *yg, marc_outputs_t *yh, marc_state_t *xg, marc_state_t *xh)
{
    marc_params_t p;
    marc_state_t a, b;
    size_t k;
    marc_init(&p, &a);
    b = a;
    if (unsealed != 0) {
        p.d.sealed = 0U;
    }
    for (k = 0U; k < n; ++k) {
        if (x0 != NULL) {
            a = x0[k];
            b = x0[k];
        }
        marc_step(&p, &a, &u[k], &yg[k]);
        marc_hand_step(&p, &b, &u[k], &yh[k]);
        xg[k] = a;
        xh[k] = b;
    }
}
