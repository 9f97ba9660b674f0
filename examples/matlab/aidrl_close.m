function varargout = aidrl_close(varargin)
%AIDRL_CLOSE Close an aidrl session and free everything it holds.
%   AIDRL_CLOSE(H) destroys the session's plant, prior and learner (a real
%   device is left at its safe input). H is invalid afterwards; closing 0 is
%   a no-op. Sessions still open when the MEX file is cleared are closed.
%
%   The arguments go to the MEX file as given, which checks them (errors
%   aidrl:argumentCount, aidrl:badArgument; see aidrl_mex.c).
  [varargout{1:nargout}] = aidrl_mex('close', varargin{:});
end
