#!/usr/bin/env bash
# The live run's wall-clock figures (issue 13, item 7): robot-server and run on loopback for about
# 60 s of elbow flexion under CTC. Prints metrics.json's live and link sections.
set -euo pipefail
exo=${EXO:-build/release/apps/exoservo}
out=${1:-runs/live-60s}
port=${PORT:-47123}
"$exo" robot-server --quiet --port "$port" --duration 90 > "$out.server.log" 2>&1 &
server=$!
sleep 1
"$exo" run --quiet ${RT:+--rt} --robot "udp://127.0.0.1:$port" --exercise docs/experiments/live-60s.yaml \
    --controller ctc --out "$out"
kill -INT "$server"; wait "$server" || true
python3 -c "import json,sys; j=json.load(open('$out/metrics.json')); print(json.dumps({'live': j['live'], 'link': j['link'], 'tick_us_p50': j['timing']['tick_us_p50']}, indent=1))"
