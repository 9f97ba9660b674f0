function varargout = aidrl_load(varargin)
%AIDRL_LOAD Replace the session's training state with a checkpoint.
%   AIDRL_LOAD(H, PATH) loads a checkpoint of AIDRL_SAVE or `aidrl train`;
%   training then continues that run and AIDRL_STEP uses its learner.
%   PATH is required: there is no default file (a missing one is the error
%   aidrl:argumentCount, a PATH that is not a non-empty character vector
%   aidrl:badArgument, a file that cannot be read aidrl:load).
  [varargout{1:nargout}] = aidrl_mex('load', varargin{:});
end
