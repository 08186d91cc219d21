#!/usr/bin/env bash
# Starts LCM's lcm-spy (or the log player GUI) with our message types on the
# class path, so every ssm message is decoded field by field.
#
# Debian 12's /usr/bin/lcm-spy and lcm-logplayer-gui cannot be used as they
# are: they pass -Xincgc, which Java 17 rejects ("Unrecognized option"), and
# they set -cp themselves, so a CLASSPATH with our jar is ignored. This
# wrapper runs the same Java classes with a working command line.
#
# Usage: logger/ssm_lcm_spy.sh [--lcm-url URL]          live traffic (lcm-spy)
#        logger/ssm_lcm_spy.sh --player LOG              lcm-logplayer-gui on LOG
# Env:   SSM_BUILD (default: build/ next to this script's repo), LCM_DEFAULT_URL.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
jar=${SSM_BUILD:-$here/build}/share/java/ssm_lcmtypes.jar
[[ -f "$jar" ]] || { echo "$jar missing: build the target ssm_lcmtypes_jar first" >&2; exit 1; }
lcm_jar=$(pkg-config --variable=classpath lcm-java 2>/dev/null || echo /usr/share/java/lcm.jar)
cp="$lcm_jar:$jar"
# lcm-spy's plots need jchart2d (Debian package libjchart2d-java); without it
# the channel list and message views still work.
[[ -f /usr/share/java/jchart2d.jar ]] && cp="$cp:/usr/share/java/jchart2d.jar"
java_opts=(-Djava.net.preferIPv4Stack=true -Xmx256m -ea -cp "$cp")
if [[ "${1:-}" == --player ]]; then
  shift
  exec java "${java_opts[@]}" lcm.logging.LogPlayer "$@"
fi
exec java "${java_opts[@]}" lcm.spy.Spy "$@"
