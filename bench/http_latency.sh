#!/bin/bash
# What plan downloads cost everyone else: `serve --sim warehouse` on loopback, then 40 status
# requests (answered on the handler threads) and 40 MJPEG feed openings (answered on the io
# thread, like every viewer's tiles and poses), idle and while two clients download plan.pdf
# back to back. Prints medians and maxima (curl's time_total and time_starttransfer).
# Usage: bench/http_latency.sh [RICHMAP=build/richmap] [PORT=18090]
B=${1:-build/richmap}; P=${2:-18090}
here=$(cd "$(dirname "$0")/.." && pwd)
log=$(mktemp)
trap 'rm -f "$log" /tmp/plan$P.pdf' EXIT
$B serve --sim warehouse --port $P --host 127.0.0.1 --webui "$here/webui" > "$log" 2>&1 &
SP=$!
for i in $(seq 60); do curl -s -o /dev/null http://127.0.0.1:$P/api/v1/status && break; sleep 0.5; done
sleep 30   # a map worth drawing
lat() { for i in $(seq 40); do curl -s -o /dev/null -w '%{time_total}\n' http://127.0.0.1:$P/api/v1/status; done | sort -n | awk '{a[NR]=$1} END {printf "status median %.1f ms, max %.1f ms", a[int(NR/2)]*1000, a[NR]*1000}';
  for i in $(seq 40); do curl -s -o /dev/null -m 0.6 -w '%{time_starttransfer}\n' http://127.0.0.1:$P/api/v1/feeds/thermal.mjpg; done | sort -n | awk '{a[NR]=$1} END {printf "; MJPEG feed first byte (io thread) median %.1f ms, max %.1f ms\n", a[int(NR/2)]*1000, a[NR]*1000}'; }
echo "idle: $(lat)"
curl -s -o /tmp/plan$P.pdf -w 'one plan.pdf: %{time_total} s\n' "http://127.0.0.1:$P/api/v1/plan.pdf"
( for k in $(seq 200); do curl -s -o /dev/null "http://127.0.0.1:$P/api/v1/plan.pdf"; done ) & L1=$!
( for k in $(seq 200); do curl -s -o /dev/null "http://127.0.0.1:$P/api/v1/plan.pdf"; done ) & L2=$!
sleep 1
echo "two clients downloading plans: $(lat)"
kill $L1 $L2 2>/dev/null; wait $L1 $L2 2>/dev/null
kill -INT $SP; wait $SP
