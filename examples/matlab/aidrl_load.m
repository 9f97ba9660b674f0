function aidrl_load(h, path)
%AIDRL_LOAD Replace the session's training state with a checkpoint.
%   AIDRL_LOAD(H, PATH) loads a checkpoint of AIDRL_SAVE or `aidrl train`;
%   training then continues that run and AIDRL_STEP uses its learner.
  aidrl_mex('load', h, path);
end
