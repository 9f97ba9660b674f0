function varargout = aidrl_open(varargin)
%AIDRL_OPEN Open an aidrl session from a manifest file or manifest text.
%   H = AIDRL_OPEN(PATH) validates the manifest at PATH, loads its plugins
%   and returns a uint64 session handle. Close it with AIDRL_CLOSE.
%   H = AIDRL_OPEN(TEXT, BASE_DIR) takes the manifest as text, resolving
%   relative paths (the evaluation episodes, plugins) against BASE_DIR.
%
%   Errors (a typo in the manifest, a missing plugin) are raised with
%   identifier aidrl:open and the library's message naming file, line, key;
%   arguments that are not non-empty character vectors with
%   aidrl:badArgument, another number of them with aidrl:argumentCount.
%
%   See also AIDRL_TRAIN, AIDRL_EVALUATE, AIDRL_STEP, AIDRL_CLOSE.
  [varargout{1:max(nargout, 1)}] = aidrl_mex('open', varargin{:});
end
