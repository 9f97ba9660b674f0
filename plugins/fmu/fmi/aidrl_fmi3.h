/*
 * The FMI 3.0 declarations aidrl's fmu plugin and its test FMUs use,
 * written from the FMI 3.0.1 specification (2.2.1-2.2.4: types, the
 * common functions; 2.3.2 and 4: co-simulation). Interface facts only, not
 * a copy of the standard's headers; only what aidrl calls is declared.
 * Model exchange 3.0 is not supported by the plugin, so not declared.
 */
#ifndef AIDRL_FMI3_H
#define AIDRL_FMI3_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef void *fmi3Instance;
typedef void *fmi3InstanceEnvironment;
typedef uint32_t fmi3ValueReference;
typedef double fmi3Float64;
typedef bool fmi3Boolean;
typedef char fmi3Char;
typedef const fmi3Char *fmi3String;

typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;

typedef void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment environment, fmi3Status status,
                                       fmi3String category, fmi3String message);
typedef void (*fmi3IntermediateUpdateCallback)(
    fmi3InstanceEnvironment environment, fmi3Float64 intermediate_time,
    fmi3Boolean intermediate_variable_set_requested, fmi3Boolean intermediate_variable_get_allowed,
    fmi3Boolean intermediate_step_finished, fmi3Boolean can_return_early, fmi3Boolean *early_return_requested,
    fmi3Float64 *early_return_time);

typedef const char *fmi3GetVersionTYPE(void);
typedef fmi3Instance fmi3InstantiateCoSimulationTYPE(
    fmi3String instance_name, fmi3String instantiation_token, fmi3String resource_path, fmi3Boolean visible,
    fmi3Boolean logging_on, fmi3Boolean event_mode_used, fmi3Boolean early_return_allowed,
    const fmi3ValueReference required_intermediate_variables[], size_t n_required_intermediate_variables,
    fmi3InstanceEnvironment environment, fmi3LogMessageCallback log_message,
    fmi3IntermediateUpdateCallback intermediate_update);
typedef void fmi3FreeInstanceTYPE(fmi3Instance instance);
typedef fmi3Status fmi3EnterInitializationModeTYPE(fmi3Instance instance, fmi3Boolean tolerance_defined,
                                                   fmi3Float64 tolerance, fmi3Float64 start_time,
                                                   fmi3Boolean stop_time_defined, fmi3Float64 stop_time);
typedef fmi3Status fmi3ExitInitializationModeTYPE(fmi3Instance instance);
typedef fmi3Status fmi3TerminateTYPE(fmi3Instance instance);
typedef fmi3Status fmi3ResetTYPE(fmi3Instance instance);
typedef fmi3Status fmi3GetFloat64TYPE(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                      fmi3Float64 values[], size_t n_values);
typedef fmi3Status fmi3SetFloat64TYPE(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                      const fmi3Float64 values[], size_t n_values);
typedef fmi3Status fmi3DoStepTYPE(fmi3Instance instance, fmi3Float64 current_communication_point,
                                  fmi3Float64 communication_step_size, fmi3Boolean no_set_fmu_state_prior,
                                  fmi3Boolean *event_handling_needed, fmi3Boolean *terminate_simulation,
                                  fmi3Boolean *early_return, fmi3Float64 *last_successful_time);

#ifdef __cplusplus
}
#endif

#endif /* AIDRL_FMI3_H */
