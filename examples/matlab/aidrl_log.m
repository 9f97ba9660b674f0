function varargout = aidrl_log(varargin)
%AIDRL_LOG Take the session's queued log messages, oldest first.
%   LINES = AIDRL_LOG(H) returns a cell array of 'level: source: text'
%   strings (the library keeps the latest 256). With no output argument the
%   lines are printed.
  [m, varargout{2:nargout}] = aidrl_mex('log', varargin{:});
  if nargout == 0
    for k = 1:numel(m)
      fprintf('  %s\n', m{k});
    end
  else
    varargout{1} = m;
  end
end
