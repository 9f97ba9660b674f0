function p = aidrl_train(h, max_steps)
%AIDRL_TRAIN Train the session's learner for a bounded number of steps.
%   P = AIDRL_TRAIN(H, MAX_STEPS) runs Algorithm 1 for up to MAX_STEPS more
%   environment steps (rounded up to whole updates of 1000 samples for the
%   paper's settings) and returns a struct with fields steps, total_steps,
%   updates, has_evaluation, last_mean_return, last_mean_abs_error (in the
%   output's unit, see AIDRL_SIGNALS), status, steps_done, done (1 once
%   [training] total_steps is reached) and stopped. Long training is a loop of calls, so the session stays
%   responsive between them:
%
%     p = aidrl_train(h, 1000);
%     while ~p.done, p = aidrl_train(h, 1000); drawnow; end
  if nargin < 2
    max_steps = 1000;
  end
  p = aidrl_mex('train', h, max_steps);
end
