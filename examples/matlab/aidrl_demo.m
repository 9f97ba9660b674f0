function result = aidrl_demo(manifest, steps, checkpoint, png)
%AIDRL_DEMO Train ResidualPPO, evaluate it, and run a tracking loop you own.
%   RESULT = AIDRL_DEMO() trains examples/residual_ppo.toml for 5000 steps
%   in slices of 1000, evaluates it on the fixed set, then simulates the
%   double tank here (RK4, docs/canonical-task.md) over set points 2, 6, 9, 4, 1 cm with
%   AIDRL_STEP computing the pump voltage every 2 s sample, and plots it.
%   AIDRL_DEMO(MANIFEST, STEPS, CHECKPOINT, PNG) sets the manifest, the
%   training steps, a checkpoint file to write ('' for none) and the PNG to
%   print the plot to ('' for no plot). Runs in MATLAB and in headless
%   Octave (octave-cli); without a working graphics toolkit the plot is
%   skipped with a note. Figures are printed as 'key = value' lines.
  if nargin < 1 || isempty(manifest)
    manifest = fullfile(fileparts(mfilename('fullpath')), '..', 'residual_ppo.toml');
  end
  if nargin < 2 || isempty(steps), steps = 5000; end
  if nargin < 3, checkpoint = ''; end
  if nargin < 4, png = 'aidrl_demo.png'; end

  fprintf('libaidrl %s\n', aidrl_mex('version'));
  h = aidrl_open(manifest);
  closer = onCleanup(@() aidrl_close(h));  % closed on error or Ctrl-C too
  s = aidrl_mex('sizes', h);
  g = aidrl_signals(h);  % the plant's names and units: figures are printed in them
  if s.n_state ~= 2 || s.n_output ~= 1 || s.n_input ~= 1 || ~strcmp(g.output_names{1}, 'x2')
    error('aidrl:demo', 'this demo simulates the double tank; %s has another plant', manifest);
  end
  unit = g.output_units{1};

  % Training is a loop of bounded calls: the session stays responsive (in
  % MATLAB, drawnow or a GUI callback could run between the slices).
  p = aidrl_mex('progress', h);
  p.done = 0;
  while p.steps < steps && ~p.done
    p = aidrl_train(h, min(1000, steps - p.steps));
    fprintf('trained %d / %d steps', p.steps, p.total_steps);
    if p.has_evaluation
      fprintf(' (last evaluation: mean |e| %.4f %s)', p.last_mean_abs_error, unit);
    end
    fprintf('\n');
  end
  aidrl_log(h);
  fprintf('trained_steps = %d\n', p.steps);
  if ~isempty(checkpoint)
    aidrl_save(h, checkpoint);
    fprintf('checkpoint = %s\n', checkpoint);
  end

  e = aidrl_evaluate(h);
  fprintf('mean_return = %.10f\nstd_return = %.10f\n', e.mean_return, e.std_return);
  fprintf('mean_abs_error = %.10f\nstd_abs_error = %.10f\n', e.mean_abs_error, e.std_abs_error);
  fprintf('output_unit: %s\n', unit);

  % The tracking run, in a loop this script owns.
  setpoints = [2 6 9 4 1];
  n = 200 * numel(setpoints);
  ts = s.sample_time_s;
  x = [0; 0];
  t = (1:n)' * ts;
  r = reshape(repmat(setpoints, 200, 1), [], 1);
  y = zeros(n, 1);
  u = zeros(n, 1);
  aidrl_reset(h);
  for k = 1:n
    u(k) = aidrl_step(h, x, x(2), r(k));
    x = tank_step(x, u(k), ts);
    y(k) = x(2);
  end
  tracking = mean(abs(r - y));
  fprintf('tracking_mean_abs_error = %.10f\n', tracking);
  fprintf('tracking_iae = %.6f\n', sum(abs(r - y)) * ts);

  if ~isempty(png)
    plot_run(t, r, y, min(max(u, 0), 10), g, png);
  end
  result = struct('steps', p.steps, 'evaluation', e, 'tracking_mean_abs_error', tracking, ...
                  't', t, 'r', r, 'y', y, 'u', u);
end

function x = tank_step(x, u, ts)
% One sample of the double tank (docs/canonical-task.md): u saturated to [0, 10] V, ten
% RK4 substeps, levels clamped at 0 after each.
  c = 0.0019; g = 981; k = 0.12;
  u = min(max(u, 0), 10);
  f = @(v) [-c * sqrt(2 * g * max(v(1), 0)) + k * u; ...
            c * sqrt(2 * g * max(v(1), 0)) - c * sqrt(2 * g * max(v(2), 0))];
  h = ts / 10;
  for i = 1:10
    k1 = f(x); k2 = f(x + 0.5 * h * k1); k3 = f(x + 0.5 * h * k2); k4 = f(x + h * k3);
    x = max(x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), 0);
  end
end

function plot_run(t, r, y, u, g, png)
% Headless Octave may have no graphics toolkit or fonts: a failed plot is a
% note, not an error, so the numbers above are still checked. Octave's
% gnuplot toolkit prints PNG through cairo (no Ghostscript needed); MATLAB
% knows only -dpng.
  if exist('OCTAVE_VERSION', 'builtin')
    device = '-dpngcairo';
    old = warning('off', 'all');  % gnuplot toolkit notices, not ours
    restore = onCleanup(@() warning(old));
  else
    device = '-dpng';
  end
  try
    f = figure('visible', 'off');
    subplot(2, 1, 1);
    plot(t, r, 'k--', t, y, 'b');
    ylabel(sprintf('%s (%s)', g.output_names{1}, g.output_units{1}));
    legend('set point', 'ResidualPPO', 'location', 'northeast');
    subplot(2, 1, 2);
    plot(t, u, 'r');
    ylabel(sprintf('%s (%s)', g.input_names{1}, g.input_units{1}));
    xlabel('time (s)');
    print(f, png, device);
    close(f);
    fprintf('plot = %s\n', png);
  catch err
    fprintf('plot skipped: %s\n', err.message);
  end
end
