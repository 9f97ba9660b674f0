function varargout = aidrl_evaluate(varargin)
%AIDRL_EVALUATE Run the fixed evaluation set with the deterministic policy.
%   E = AIDRL_EVALUATE(H) returns a struct with mean_return, std_return,
%   mean_abs_error and std_abs_error (over episodes, population std; with
%   several outputs |e| is the sum over outputs), the per-episode vectors
%   returns and mean_abs_errors, and each output's own figures,
%   output_mean_abs_error and output_std_abs_error (one row per output);
%   the same figures as `aidrl evaluate --json` on the same manifest and
%   checkpoint. Figures are in the plant's units (AIDRL_SIGNALS).
  [varargout{1:max(nargout, 1)}] = aidrl_mex('evaluate', varargin{:});
end
