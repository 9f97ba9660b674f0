function u = aidrl_step(h, x, y, r)
%AIDRL_STEP One control step for a loop you own.
%   U = AIDRL_STEP(H, X, Y, R) returns the input for the measured state X,
%   output Y and set point R, by the law the session trained (prior plus the
%   learner's mean action). The session's own plant is not stepped: apply U
%   to your plant (or Simulink model) and call again next sample. Call
%   AIDRL_RESET before each new run.
  u = aidrl_mex('step', h, x, y, r);
end
