function varargout = aidrl_train(varargin)
%AIDRL_TRAIN Train the session's learner for a bounded number of steps.
%   P = AIDRL_TRAIN(H, MAX_STEPS) runs Algorithm 1 for up to MAX_STEPS more
%   environment steps (rounded up to whole updates of 1000 samples for the
%   paper's settings) and returns a struct with fields steps, total_steps,
%   updates, has_evaluation, last_mean_return, last_mean_abs_error (in the
%   output's unit, see AIDRL_SIGNALS), status, steps_done, done (1 once
%   [training] total_steps is reached) and stopped. Long training is a loop
%   of calls, so the session stays responsive between them:
%
%     p = aidrl_train(h, 1000);
%     while ~p.done, p = aidrl_train(h, 1000); drawnow; end
%
%   P = AIDRL_TRAIN(H) trains 1000 steps. MAX_STEPS is a whole number >= 0
%   given as a real numeric scalar (1000, int32(1000)); text, [], NaN, 1.5
%   or -5 are refused with aidrl:badArgument.
  args = varargin;
  if numel(args) == 1
    args{2} = 1000;
  end
  [varargout{1:max(nargout, 1)}] = aidrl_mex('train', args{:});
end
