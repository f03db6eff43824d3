# Bash completion for `splash` and `splash-calibrate`: subcommands, options, and the values of the
# options that take a fixed set (--format, --range-policy, --wet-law), a model (the built-in names
# and *.toml files), a file or a folder.
#
# Installed as PREFIX/share/bash-completion/completions/splash and .../splash-calibrate, where
# bash-completion finds it when the program is first completed; elsewhere, `source` this file.
# Subcommands and options are read from the program's own --help, so that the completion offers what
# the installed program takes, whichever version it is.

# The names in one section ("Subcommands:" or "Options:") of `PROGRAM [SUBCOMMAND] --help`.
_splash_help_names() {
  local program=$1 section=$2
  shift 2
  "$program" "$@" --help 2>/dev/null | awk -v section="$section" '
    /^[A-Za-z][^ ]*:$/ { in_section = ($0 == section); next }
    /^$/ { in_section = 0 }
    in_section && /^  [^ ]/ { n = split($1, names, ","); for (i = 1; i <= n; i++) print names[i] }'
}

# COMPREPLY for `PROGRAM SUBCOMMAND ... OPTION <TAB>`; returns 1 when OPTION takes no value of ours.
_splash_option_values() {
  local program=$1 subcommand=$2 option=$3 current=$4 words
  case "$option" in
    --format)
      if [[ $subcommand == sample ]]; then words="csv jsonl"; else words="table csv json"; fi ;;
    --range-policy) words="error warn extrapolate" ;;
    --wet-law) words="smooth paper" ;;
    --model)
      words=$("$program" models --format csv 2>/dev/null | awk -F, 'NR > 2 { print $1 }')
      compopt -o filenames 2>/dev/null
      COMPREPLY=($(compgen -W "$words" -- "$current") $(compgen -f -X '!*.toml' -- "$current") $(compgen -d -- "$current"))
      return 0 ;;
    -o | --output | --ejecta)
      compopt -o filenames 2>/dev/null
      COMPREPLY=($(compgen -f -- "$current"))
      return 0 ;;
    --report | --check)
      compopt -o filenames 2>/dev/null
      COMPREPLY=($(compgen -d -- "$current"))
      return 0 ;;
    *) return 1 ;;
  esac
  COMPREPLY=($(compgen -W "$words" -- "$current"))
}

_splash_complete() {
  local program=${COMP_WORDS[0]} current=${COMP_WORDS[COMP_CWORD]} previous=${COMP_WORDS[COMP_CWORD - 1]}
  local subcommand="" i
  for ((i = 1; i < COMP_CWORD; i++)); do
    if [[ ${COMP_WORDS[i]} != -* ]]; then subcommand=${COMP_WORDS[i]}; break; fi
  done
  COMPREPLY=()
  if [[ -z $subcommand ]]; then
    COMPREPLY=($(compgen -W "$(_splash_help_names "$program" Subcommands:) $(_splash_help_names "$program" Options:)" -- "$current"))
    return 0
  fi
  if [[ $previous == -* ]] && _splash_option_values "$program" "$subcommand" "$previous" "$current"; then
    return 0
  fi
  if [[ $current == -* ]]; then
    COMPREPLY=($(compgen -W "$(_splash_help_names "$program" Options: "$subcommand")" -- "$current"))
    return 0
  fi
  # Positionals: a campaign file (run, merge), results folders (fit).
  compopt -o filenames 2>/dev/null
  case "$subcommand" in
    run | merge) COMPREPLY=($(compgen -f -X '!*.toml' -- "$current") $(compgen -d -- "$current")) ;;
    fit) COMPREPLY=($(compgen -d -- "$current")) ;;
  esac
  return 0
}

complete -F _splash_complete splash splash-calibrate
