function varargout = aidrl_save(varargin)
%AIDRL_SAVE Write a checkpoint of the session's training state.
%   AIDRL_SAVE(H, PATH) writes the file format of `aidrl train`, so the CLI
%   can evaluate or continue it: aidrl evaluate MANIFEST --checkpoint PATH.
%   PATH is required: there is no default file (a missing one is the error
%   aidrl:argumentCount, a PATH that is not a non-empty character vector
%   aidrl:badArgument, a file that cannot be written aidrl:save).
  [varargout{1:nargout}] = aidrl_mex('save', varargin{:});
end
