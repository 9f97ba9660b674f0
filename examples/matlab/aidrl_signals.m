function varargout = aidrl_signals(varargin)
%AIDRL_SIGNALS Names and units of the session's plant signals.
%   G = AIDRL_SIGNALS(H) returns a struct with the cell arrays state_names,
%   state_units, output_names, output_units, input_names and input_units,
%   one entry per element of x, y and u, as the plant declares them. Every
%   figure aidrl_evaluate and aidrl_train return is in these units (with
%   several outputs, the summed figures are in their common unit), e.g.
%
%     g = aidrl_signals(h);
%     e = aidrl_evaluate(h);
%     fprintf('mean |e| %.4f %s per step\n', e.mean_abs_error, g.output_units{1});
  [varargout{1:max(nargout, 1)}] = aidrl_mex('signals', varargin{:});
end
