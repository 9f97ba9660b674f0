function aidrl_save(h, path)
%AIDRL_SAVE Write a checkpoint of the session's training state.
%   AIDRL_SAVE(H, PATH) writes the file format of `aidrl train`, so the CLI
%   can evaluate or continue it: aidrl evaluate MANIFEST --checkpoint PATH.
  aidrl_mex('save', h, path);
end
