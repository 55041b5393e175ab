#!/usr/bin/env bash
# ppconv, as scripts/test-regress.sh's --ppconv: the run with view.yaw=13 crashes (SIGSEGV), the run
# with view.yaw=17 loses its --fault; everything else runs $PPCONV_REAL unchanged.
case " $* " in
  *" view.yaw=13 "*) kill -SEGV $$ ;;
  *" view.yaw=17 "*)
    args=()
    while [ $# -gt 0 ]; do
      if [ "$1" = --fault ]; then shift 2; continue; fi
      args+=("$1")
      shift
    done
    exec "$PPCONV_REAL" "${args[@]}" ;;
esac
exec "$PPCONV_REAL" "$@"
