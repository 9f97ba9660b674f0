function varargout = aidrl_step(varargin)
%AIDRL_STEP One control step for a loop you own.
%   U = AIDRL_STEP(H, X, Y, R) returns the input for the measured state X,
%   output Y and set point R, by the law the session trained (prior plus the
%   learner's mean action). The session's own plant is not stepped: apply U
%   to your plant (or Simulink model) and call again next sample. Call
%   AIDRL_RESET before each new run.
%
%   X, Y and R are real, full (not sparse) double vectors, row or column,
%   with as many elements as the plant has states and outputs (see
%   aidrl_mex('sizes', H)); anything else is refused with aidrl:badArgument
%   before the library sees it, non-finite values with aidrl:step.
  [varargout{1:max(nargout, 1)}] = aidrl_mex('step', varargin{:});
end
