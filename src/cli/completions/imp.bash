# bash completion for imp: its subcommands, and each subcommand's options, read from
# imp's own --help so that they follow the installed version.
_imp() {
    local imp=${COMP_WORDS[0]} cur=${COMP_WORDS[COMP_CWORD]} previous=${COMP_WORDS[COMP_CWORD-1]}
    if ((COMP_CWORD == 1)); then
        local commands
        commands=$("$imp" --help 2>/dev/null | sed -n '/^Subcommands:/,$ s/^  \([a-z]*\) .*/\1/p')
        mapfile -t COMPREPLY < <(compgen -W "$commands --help --version" -- "$cur")
        return
    fi
    case $previous in
        --colormap) mapfile -t COMPREPLY < <(compgen -W "jet hsv viridis coolwarm gray" -- "$cur"); return ;;
        --color) mapfile -t COMPREPLY < <(compgen -W "mean gauss kmax kmin none" -- "$cur"); return ;;
        --mesher) mapfile -t COMPREPLY < <(compgen -W "dual cubes" -- "$cur"); return ;;
        -o|--output) mapfile -t COMPREPLY < <(compgen -f -- "$cur"); return ;;
    esac
    if [[ $cur == -* ]]; then
        local options
        options=$("$imp" "${COMP_WORDS[1]}" --help 2>/dev/null | grep -o -- '--[a-z][a-z-]*' | sort -u)
        mapfile -t COMPREPLY < <(compgen -W "$options" -- "$cur")
        return
    fi
    mapfile -t COMPREPLY < <(compgen -f -X '!*.imp' -- "$cur"; compgen -d -- "$cur")
}
complete -o filenames -F _imp imp
