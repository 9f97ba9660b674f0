%AIDRL_LOADLIBRARY_DEMO The C API straight from MATLAB, without the MEX file.
%   MATLAB's loadlibrary parses aidrl.h and calllib calls libaidrl directly.
%   MATLAB only: Octave has no loadlibrary (use AIDRL_DEMO, the MEX path,
%   there). Set the environment variable AIDRL_PREFIX to the install prefix
%   (default /usr/local) before running.
%
%   aidrl.h is written for this parser: plain C, an include guard, only
%   <stdint.h>, no function pointers, unions, bit fields, varargs or struct
%   arrays, every function returning an int32 status. Handles are uint64
%   ids; out-params are passed as libpointer and read from .Value; text
%   buffers are passed as a blank string and come back as an extra output.

prefix = getenv('AIDRL_PREFIX');
if isempty(prefix), prefix = '/usr/local'; end
incdir = fullfile(prefix, 'include');
if ~libisloaded('libaidrl')
  loadlibrary(fullfile(prefix, 'lib', 'libaidrl.so'), fullfile(incdir, 'aidrl', 'aidrl.h'), ...
              'includepath', incdir, 'alias', 'libaidrl');
end
AIDRL_EMPTY = 102;  % aidrl.h's #defines are not visible to MATLAB

manifest = fullfile(fileparts(mfilename('fullpath')), '..', 'residual_ppo.toml');
hp = libpointer('uint64Ptr', uint64(0));
check_status(calllib('libaidrl', 'aidrl_open_file', manifest, hp), uint64(0));
h = hp.Value;

% Train 5000 steps in slices of 1000: MATLAB stays responsive in between.
done = libpointer('uint64Ptr', uint64(0));
for k = 1:5
  st = calllib('libaidrl', 'aidrl_train', h, uint64(1000), done);
  check_status(st, h);
  fprintf('slice %d: %d steps (%s)\n', k, done.Value, calllib('libaidrl', 'aidrl_status_text', st));
end

% The plant's output unit (C API 1.1): figures are in it. AIDRL_SIGNAL_OUTPUT = 1.
[st, unit] = calllib('libaidrl', 'aidrl_signal_unit', h, int32(1), uint32(0), blanks(64), uint32(64), ...
                        libpointer('uint32Ptr', uint32(0)));
check_status(st, h);
unit = strtrim(unit);

% Evaluate on the fixed set.
mr = libpointer('doublePtr', 0); sr = libpointer('doublePtr', 0);
ma = libpointer('doublePtr', 0); sa = libpointer('doublePtr', 0);
check_status(calllib('libaidrl', 'aidrl_evaluate', h, mr, sr, ma, sa), h);
fprintf('mean return %.4f (std %.4f), mean |e| %.4f %s (std %.4f)\n', mr.Value, sr.Value, ma.Value, unit, ...
        sa.Value);

% One control step for a loop owned here: empty tanks, set point 5 cm.
u = libpointer('doublePtr', 0);
check_status(calllib('libaidrl', 'aidrl_reset', h), h);
check_status(calllib('libaidrl', 'aidrl_control_step', h, [0 0], uint32(2), 0, uint32(1), 5, uint32(1), ...
                     u, uint32(1)), h);
fprintf('u at empty tanks, r = 5 cm: %.4f V\n', u.Value);

% Log messages are polled; there are no callbacks into MATLAB.
level = libpointer('int32Ptr', int32(0));
needed = libpointer('uint32Ptr', uint32(0));
while true
  [st, ~, text] = calllib('libaidrl', 'aidrl_log_pop', h, level, blanks(1024), uint32(1024), needed);
  if st == AIDRL_EMPTY, break; end
  fprintf('  log[%d] %s\n', level.Value, text);
end

calllib('libaidrl', 'aidrl_close', h);
unloadlibrary('libaidrl');

function check_status(status, h)
% A negative status: raise it with the library's message.
  if status < 0
    [~, msg] = calllib('libaidrl', 'aidrl_errmsg', h, blanks(2048), uint32(2048), libpointer('uint32Ptr', uint32(0)));
    error('aidrl:calllib', '%s: %s', calllib('libaidrl', 'aidrl_status_text', status), strtrim(msg));
  end
end
