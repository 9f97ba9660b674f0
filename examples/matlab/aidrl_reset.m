function varargout = aidrl_reset(varargin)
%AIDRL_RESET Start a new run of a loop you own (see AIDRL_STEP).
%   AIDRL_RESET(H) clears the prior's memory and the integrated error; the
%   learner is unchanged.
  [varargout{1:nargout}] = aidrl_mex('reset', varargin{:});
end
