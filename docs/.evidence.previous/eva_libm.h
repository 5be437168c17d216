/* ACSL contracts of the libm functions EVA has no builtin for: an assumption on the
 * C library (C99 7.12: tanh is in [-1, 1], expm1(x) > -1; both finite for finite
 * x, expm1 for x <= 709). */
/*@ requires finite_arg: \is_finite(x);
    assigns \result \from x;
    ensures finite_result: \is_finite(\result);
    ensures range: -1.0 <= \result <= 1.0; */
extern double tanh(double x);
/*@ requires finite_arg: \is_finite(x);
    assigns \result \from x;
    ensures finite_result: \is_finite(\result);
    ensures range: -1.0f <= \result <= 1.0f; */
extern float tanhf(float x);
/*@ requires finite_arg: \is_finite(x) && x <= 709.0;
    assigns \result \from x;
    ensures finite_result: \is_finite(\result);
    ensures range: \result >= -1.0; */
extern double expm1(double x);
/*@ requires finite_arg: \is_finite(x) && x <= 88.0f;
    assigns \result \from x;
    ensures finite_result: \is_finite(\result);
    ensures range: \result >= -1.0f; */
extern float expm1f(float x);
