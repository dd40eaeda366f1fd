#!/usr/bin/env bash
# Replays the hostile inputs of issue 13 through the ldtrack binary (a report, not a test: the
# unit tests assert each case): one line per case, tab-separated, with the
# exit code and the first line of the message.
# Usage: tests/fuzz/hostile_inputs.sh [LDTRACK_BINARY (default build/ldtrack)] | column -t -s "$(printf "\t")"
R="$(cd "$(dirname "$0")/../.." && pwd)"
L="$(realpath "${1:-$R/build/ldtrack}")"; T="$(mktemp -d)"; cd "$T"
D=$R/scenarios/suite/default.yaml; U=$R/robot/urdf/service_robot.urdf
run() { local name="$1"; shift; local out; out=$(timeout 120 "$@" 2>&1); local rc=$?; printf '%s\t%s\t%s\n' "$name" "$rc" "$(echo "$out" | grep -m1 -iE 'error|warn|refus|not |must|cannot|seed' | cut -c1-150)"; }
scen() { sed "$1" $D > $T/$2.yaml; }
# scenario YAML
printf '[a, b]: 1\nname: x\n' > lk.yaml; run "yaml list as key" $L generate lk.yaml -o o --frames 1
printf 'name: x\nname: y\nscene: corridor\n' > dup.yaml; run "yaml duplicate key" $L generate dup.yaml -o o --frames 1
mkdir -p adir.yaml; run "scenario is a folder" $L generate adir.yaml -o o --frames 1
scen 's/spawn_region: spawn_east/spawn_region: nowhere/' r1; run "unknown spawn_region" $L generate r1.yaml -o o --frames 1
scen 's/goal_region: goal_west/goal_region: nowhere/' r2; run "unknown goal_region" $L generate r2.yaml -o o --frames 1
scen 's/spawn_region: spawn_east/spawn: [500, 0]/' r3; run "spawn outside the floor" $L generate r3.yaml -o o --frames 1
scen 's/spawn_region: spawn_east/spawn: [0, 0]\n    waypoints: []/' r4; run "empty waypoints" $L generate r4.yaml -o o --frames 1
grep -v '^frames' $D > d1.yaml; echo 'duration: 1e300' >> d1.yaml; run "duration 1e300" $L generate d1.yaml -o o
grep -v '^fps' $D > f1.yaml; echo 'fps: 1e-300' >> f1.yaml; run "fps 1e-300" $L generate f1.yaml -o o --frames 1
scen 's/velocity: \[[^]]*\]/velocity: [1e308, 0]/' v1; run "robot velocity 1e308" $L generate v1.yaml -o o --frames 1
printf 'name: x\nscene: corridor\npeople:\n' > p1.yaml; for k in 1 2 3; do echo '  - {count: 400, spawn_region: spawn_west}' >> p1.yaml; done; run "1200 people in 3 groups" $L generate p1.yaml -o o --frames 1
run "--seed -1" $L generate -o o --frames 1 --seed -1
run "--frames 2000000" $L generate -o o --frames 2000000
run "--cameras front,front" $L generate -o o --frames 1 --cameras front,front
# URDF
urdf() { sed "s|urdf: default|urdf: $T/$1|" $D > $T/u_$1.yaml; run "$2" $L generate $T/u_$1.yaml -o o --frames 1; }
sed '0,/<sphere radius="[^"]*"/s//<sphere radius="nan"/' $U > nan.urdf; urdf nan.urdf "URDF sphere radius nan"
printf '<robot name="r"><link name="a"/></robot>\n<!-- open\n' > c.urdf; urdf c.urdf "URDF unclosed comment"
printf '<!DOCTYPE robot\n<robot name="r"><link name="a"/></robot>\n' > dt.urdf; urdf dt.urdf "URDF unclosed DOCTYPE"
mkdir -p ud.urdf; urdf ud.urdf "URDF is a folder"
printf '<robot name="r"><link name="a"/><link name="b"/><link name="c"/><joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint><joint name="j2" type="fixed"><parent link="b"/><child link="c"/></joint><joint name="j3" type="fixed"><parent link="c"/><child link="b"/></joint></robot>\n' > tp.urdf; urdf tp.urdf "URDF link with two parents"
python3 -c "print('<robot name=\"d\">' + '<a>'*200000 + '</a>'*200000 + '</robot>')" > deep.urdf; urdf deep.urdf "URDF nested 200000 deep"
sed 's/width="640"/width="100000"/' $U > big.urdf; urdf big.urdf "URDF camera width 100000"
sed 's/width="640"/width="4294967297"/' $U > wrap.urdf; urdf wrap.urdf "URDF camera width 2^32+1"
# MOT files and eval
mkdir -p seq/gt; printf '1,1,10,10,20,40,1,1,1\n100000000,1,10,10,20,40,1,1,1\n' > seq/gt/gt.txt
printf '[Sequence]\nname=seq\nseqLength=100000000\nimWidth=640\nimHeight=480\nframeRate=30\n' > seq/seqinfo.ini
printf '1,5,10,10,20,40,1,-1,-1,-1\n99999999,5,10,10,20,40,1,-1,-1,-1\n' > res.txt
run "eval seqLength 1e8, 2 rows (/usr/bin/time)" /usr/bin/time -f "error-free: %e s %M KB" $L eval --gt seq --res res.txt
head -c 1000000000 /dev/zero > nul.txt; run "eval 1 GB all-NUL results" /usr/bin/time -f "%e s %M KB" $L eval --gt seq --res nul.txt; rm nul.txt
printf '\xEF\xBB\xBF1,5,10,10,20,40,1,-1,-1,-1\n' > bom.txt; printf '[Sequence]\nseqLength=5\n' > seq/seqinfo.ini; printf '1,1,10,10,20,40,1,1,1\n' > seq/gt/gt.txt; run "results with a UTF-8 BOM" $L eval --gt seq --res bom.txt --json bom.json
printf '1,1,10,10,20,40,1,444444444444,1\n' > cls.txt; cp cls.txt seq/gt/gt.txt; run "gt class beyond int" $L eval --gt seq --res bom.txt
# output folders
echo x > afile; run "-o afile/sub" $L generate -o afile/sub --frames 1
run "merge -o FILE" $L merge o -o afile
# weights
mkdir -p w; : > w/empty.pt; cp "$R/tracker/ldtrack/weights/small.json" w/empty.json; run "empty .pt" $L run --tracker ldtrack --detector ldtrack --ldtrack-weights w/empty.pt --frames 2 -o wo
rm -rf "$T"
