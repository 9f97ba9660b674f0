#!/bin/sh
# Writes the manifest reference (Markdown) to stdout, from the parameter
# schemas the plugins and the core declare, so the page cannot drift from
# the code:
#
#   docs/generate-manifest-reference.sh build/bin/aidrl > docs/manifest-reference.md
#   docs/generate-manifest-reference.sh build/bin/aidrl OUT.md
#
# Every plugin `aidrl plugins` finds (plants, then priors, then learners) and
# the core sections are described with `aidrl describe NAME --markdown`. The
# docs target runs this; the test docs/manifest_reference_up_to_date fails
# when the committed file differs from what it prints.
set -eu
cli=${1:?usage: generate-manifest-reference.sh path/to/aidrl [OUT.md]}
case $cli in /*) ;; */*) cli=$(pwd)/$cli ;; esac  # a bare name is looked up on PATH
if [ $# -ge 2 ]; then
  # Into a file: written whole or not at all.
  out=$2
  sh "$0" "$cli" > "$out.tmp" && mv "$out.tmp" "$out"
  exit
fi
# Run from an empty folder (the current folder is not searched, but a
# relative path printed would differ), and AIDRL_PLUGIN_PATH could add
# plugins that are not part of aidrl.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
unset AIDRL_PLUGIN_PATH

# Table rows are printed as cells joined by " | "; a cell may itself hold a
# '|' ("rk4|euler", "-|r - y|"), which would split the row. Escape those.
escape_cells() {
  awk '
    function esc(c,   out, i, ch) {
      out = ""
      for (i = 1; i <= length(c); i++) {
        ch = substr(c, i, 1)
        if (ch == "|" && substr(c, i - 1, 1) != "\\") out = out "\\|"; else out = out ch
      }
      return out
    }
    /^\| .* \|$/ {
      body = substr($0, 3, length($0) - 4)
      n = split(body, cells, / \| /)
      line = "|"
      for (i = 1; i <= n; i++) line = line " " esc(cells[i]) " |"
      print line
      next
    }
    { print }'
}

# describe prints the plugin's file path under its description; paths
# differ between machines, so they are left out.
describe() {
  "$cli" describe "$1" --markdown | grep -v '^  /.*\.so$' | escape_cells
}

cat <<'HEAD'
# Manifest reference

A manifest is a TOML file with one table per part of the experiment. This
page is generated from the parameter schemas the plugins and the core
declare (`docs/generate-manifest-reference.sh`, run by the `docs` target), so
it lists exactly what this build accepts; `aidrl describe NAME` prints the
same for one plugin or section.

| table | what it holds |
|---|---|
| `[plant]` | `plugin = "..."` and that plant's parameters (required) |
| `[prior]` | `plugin = "..."` and that prior controller's parameters (absent: plain RL); a `[prior.tuning_plant]` subtable names a plant to tune on |
| `[learner]` | `plugin = "..."` and that learner's parameters (absent: evaluate the prior alone) |
| `[task]` | the set-point task: episodes, reward, observation and action mapping; an `ensemble` table of `[low, high]` plant parameter ranges |
| `[training]` | Algorithm 1: seed, steps, episodes per update, evaluation schedule |
| `[evaluation]` | the fixed evaluation episodes: a CSV, or a set drawn from `[task]` ([evaluation-set.md](evaluation-set.md)) |
| `[safety]` | the safety supervisor between controller and plant |
| `[tuning]` | how a prior with a `tune` function is tuned |
| `[tracking]` | the tracking run of `aidrl simulate`, reports and experiments: set points (one list per output), samples each, start state |
| `[plugins]` | `path = ["folder", ...]`: folders to search for plugins, relative to the manifest (see below) |

Every key is checked: an unknown key, a wrong type or a value out of range is
an error that names the file, the line and the key, and suggests the closest
known key. Keys left out take the defaults below, which reproduce the paper
(docs/canonical-task.md). A value a command-line option overrides (`--steps`,
`--set`) is still checked. A key of `[task]` that holds one value per
output, state or input takes one number for every entry or a list with one
per entry (`setpoint_max = [8, 12]`); its default comes from the plant's
declared ranges, and a set-point or initial range must lie inside the
plant's nominal range and not be empty ([observation.md](observation.md)).
Set points and initial states in every row of the evaluation CSV and in
`[tracking]` must be finite and inside the plant's nominal range widened by
its width on each side (the double tank's nominal levels [0, 10] cm admit
[-10, 20] cm). A manifest, an evaluation CSV or a
checkpoint must be a regular file (a FIFO or a device such as `/dev/zero` is
refused at once); a manifest or a CSV must hold no NUL byte and at most
64 MiB.

Plugins are searched in the `--plugin-path` folders, then the folders of
`[plugins] path`, `AIDRL_PLUGIN_PATH`, the build tree and the install
prefix. The manifest's own folder is searched only when `path` names it
(`path = ["."]`); a folder or plugin file that others can write is refused.
`aidrl report` ignores the `[plugins]` path of a run folder's manifest.

HEAD

printf '## Core sections\n\n'
for section in task training evaluation safety tuning tracking; do
  if out=$("$cli" describe "$section" --markdown 2>/dev/null); then
    printf '%s\n' "$out" | escape_cells
    printf '\n'
  else
    # A core section this CLI cannot describe yet: say so instead of failing,
    # so the page still builds and names what is missing.
    printf '### [%s]\n\n`aidrl describe %s` is not available in this build; run `aidrl describe --help`.\n\n' \
      "$section" "$section"
    echo "generate-manifest-reference.sh: warning: 'aidrl describe $section' failed" >&2
  fi
done

# Plugin names by kind, from the text listing (NAME KIND VERSION ...).
"$cli" plugins > plugins.txt
for kind in plant prior learner; do
  names=$(awk -v k="$kind" '$2 == k { print $1 }' plugins.txt | sort)
  [ -n "$names" ] || continue
  case $kind in
    plant) printf '## Plants: `[plant]`\n\n' ;;
    prior) printf '## Priors: `[prior]`\n\n' ;;
    learner) printf '## Learners: `[learner]`\n\n' ;;
  esac
  for name in $names; do
    describe "$name"
    printf '\n'
  done
done
