function aidrl_reset(h)
%AIDRL_RESET Start a new run of a loop you own (see AIDRL_STEP).
%   AIDRL_RESET(H) clears the prior's memory and the integrated error; the
%   learner is unchanged.
  aidrl_mex('reset', h);
end
