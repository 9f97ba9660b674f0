function e = aidrl_evaluate(h)
%AIDRL_EVALUATE Run the fixed evaluation set with the deterministic policy.
%   E = AIDRL_EVALUATE(H) returns a struct with mean_return, std_return,
%   mean_abs_error_cm and std_abs_error_cm (over episodes, population std)
%   and the per-episode vectors returns and mean_abs_errors_cm; the same
%   figures as `aidrl evaluate --json` on the same manifest and checkpoint.
  e = aidrl_mex('evaluate', h);
end
