"""The paper's equations, written once as CasADi expressions.

Each module holds one part of the paper and says which equations it implements.
The functions take and return CasADi SX expressions (or plain floats) so that the
same law is used for symbolic analysis, code generation and simulation.

Index, paper equation -> function (Chantranuwathana & Peng 2004):

- Eq. (1), (2) quarter car ............ suspension.accelerations
- Eq. (3) state space, A B G C D ...... suspension.state_derivative, .measured, .linear_matrices
- Eq. (4) hydraulic actuator .......... actuator.coefficients, .force_rate, .orifice_drop;
                                        valve lag (the rig) actuator.spool_rate
- Eq. (5) LQ main loop ................ design: codegen/mainloop/lq.py; the law F_d = -K X:
                                        main_loop.force_demand
- Section 3.1 LQG observer ............ design: codegen/mainloop/kalman.py; the sampled
                                        observer X+ = Phi X + Gam_F F + L_d Y: main_loop.observer_step
- Section 4.1 PD force loop ........... pd.step; the valve current i_sv = x_sp / K_sv:
                                        actuator.valve_current
- Eq. (6) normalised force dynamics ... arc.plant_terms
- Eq. (7) inversion to the spool ...... arc.spool
- Eq. (8) u = u_1a + u_1s, pi(.) ...... arc.control, projection.pi_smooth
- Eq. (9) ARC adaptation .............. arc.update
- Eq. (11) A_z ........................ marc.A_z
- Eq. (12), (13) swapping filters ..... marc.filter_step, .flow_term, .open_loop_input
- Eq. (14), (19) prediction error ..... marc.prediction_error
- Eq. (16) mu(.), Theta(.) ............ projection.mu, projection.saturate
- Eq. (17) phi(.) ..................... projection.phi
- Eq. (18) command filter ............. command_filter.zoh_step, .outputs
- Eq. (20)-(23) least-squares update .. marc.update: replaced by recursive least squares
                                        over (theta, [lam], mu, k_f) with its full covariance
                                        (docs/identifier.md); its prior marc.prior_variances
- Eq. (11)-(23) the whole identifier,
  one sample (wiring of the above) .... marc.identify
- not in the paper (docs/identifier.md): friction regressor marc.friction_filter_step,
  orifice friction path marc.orifice_friction_step, known valve lag marc.valve_step,
  marc.valve_mean; the orifice flow f_b of marc.flow_term and the valve time constant's
  regressor marc.valve_time_term; the regression low-pass marc.lowpass_step; non-finite
  guard marc.all_finite
- the force laws as values (what systems, config, sample_check, the study ask):
  law.ForceLaw; arc.LAW, marc.LAW, pd.LAW, listed in LAWS below
- not in the paper, the rig (simulation only): its own actuator values ([rig]), valve lag
  (first or second order: rig.valve_rates), friction F_m = F_a + k_f v_rel (+ Coulomb,
  rig.coulomb), the spool command's transport delay (rig.delayed_commands), disturbance,
  true bulk modulus: rig.state_derivative, rig.load_cell, rig.measured
"""
from . import arc, marc, pd
from .law import ForceLaw

# Every packaged force law (a new one: its module with a ForceLaw, its [section] in
# defaults.toml, one entry here; docs/architecture.md, "Adding a force law").
LAWS: tuple[ForceLaw, ...] = (arc.LAW, marc.LAW, pd.LAW)
