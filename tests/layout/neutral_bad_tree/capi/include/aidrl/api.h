/* A miniature C API header for check_plant_neutral_selftest.cmake. */
/** The mean |e| in cm per step. */
double mean_abs_error(void);
/** Figures as docs/canonical-task.md gives them: 5 V, 200 samples = 400 s. */
double reference(void);
/* The unit of every figure is the plant's own. */
