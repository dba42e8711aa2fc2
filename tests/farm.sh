#!/bin/sh
# farm.sh BUILD: the farm recipes of doc/farm.md, run here as the
# schedulers would run them: GNU parallel over local processes, the Slurm
# array script and the Kubernetes Indexed Job's task command with the
# variables those schedulers set. Each must give the frames of one whole run
# byte for byte. Then the y4m stream, and ffmpeg on it where ffmpeg is
# installed. Prints a line per recipe and "N passed, N failed, N skipped".
set -u
build=$1
top=$(pwd)
work=$build/farm-test
rm -rf "$work"
mkdir -p "$work"
name=farm
. tests/report.sh
export RENDER_FRAME="$top/$build/render-frame"
scene=scenes/solar_system.xml
size=96x54
last=23
"$RENDER_FRAME" $scene --size $size --threads 1 -q --start 0 --end $last -o "$work/whole/f-%04d.png"
same() { # DIR: the same files as the whole run
    [ "$(ls "$1"/f-*.png 2>/dev/null | wc -l)" -eq $((last + 1)) ] || return 1
    for f in "$work"/whole/f-*.png; do cmp -s "$f" "$1/$(basename "$f")" || return 1; done
}

# GNU parallel: four tasks, two at a time; PARALLEL_SEQ is each one's index.
if command -v parallel > /dev/null 2>&1; then
    parallel --will-cite -j 2 -N0 sh scripts/farm/task.sh $scene "$work/parallel/f-%04d.png" 0 $last 4 \
        --size $size --threads 1 ::: 1 2 3 4 &&
        same "$work/parallel" && [ "$(ls "$work"/parallel/manifest-*-of-4.tsv | wc -l)" -eq 4 ] &&
        ok "GNU parallel, 4 tasks 2 at a time: the whole run's $((last + 1)) frames, 4 manifests" ||
        bad "GNU parallel"
else
    skipped "GNU parallel is not installed (Debian's parallel package)"
fi

# Slurm: the array script itself, for tasks 1 to 3 of an --array=1-3.
for id in 1 2 3; do
    SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=1 \
        SCENE=$scene OUT="$work/slurm/f-%04d.png" FIRST=0 LAST=$last SIZE=$size \
        sh scripts/farm/slurm.sbatch || bad "slurm task $id"
done
same "$work/slurm" && ok "Slurm job array (3 tasks): the whole run's frames" || bad "Slurm job array"

# Kubernetes: the Indexed Job's command, with JOB_COMPLETION_INDEX 0 to N-1
# as its pods get it. The manifest must be an Indexed Job whose completions
# are the shards its command names.
k8s=scripts/farm/k8s-indexed-job.yaml
completions=$(awk '/completions:/ { print $2 }' $k8s)
shards=$(grep -A1 'task.sh' $k8s | tail -n 1 | grep -o '"[0-9][0-9]*"' | tail -n 1 | tr -d '"')
if grep -q 'completionMode: Indexed' $k8s && [ "$completions" = "$shards" ]; then
    for index in 0 1 2 3 4; do
        JOB_COMPLETION_INDEX=$index sh scripts/farm/task.sh $scene "$work/k8s/f-%04d.png" 0 $last 5 \
            --size $size --threads 1 || bad "k8s index $index"
    done
    same "$work/k8s" && ok "Kubernetes Indexed Job's task (5 indexes): the whole run's frames" ||
        bad "Kubernetes Indexed Job"
else
    bad "$k8s: not an Indexed Job with completions ($completions) = shards ($shards)"
fi

# The y4m stream: a header with the rate, then a FRAME line and 3 planes a frame.
"$RENDER_FRAME" $scene --size $size --frames 3 --fps 30 -q -o - --y4m > "$work/s.y4m"
want=$(( $(printf 'YUV4MPEG2 W96 H54 F30:1 Ip A1:1 C444\n' | wc -c) + 3 * (6 + 96 * 54 * 3) ))
if [ "$(head -n 1 "$work/s.y4m")" = "YUV4MPEG2 W96 H54 F30:1 Ip A1:1 C444" ] &&
    [ "$(wc -c < "$work/s.y4m")" -eq "$want" ]; then
    ok "a y4m stream of 3 frames at 30 fps"
else
    bad "y4m stream: $(wc -c < "$work/s.y4m") bytes, expected $want"
fi
if command -v ffmpeg > /dev/null 2>&1 && command -v ffprobe > /dev/null 2>&1; then
    ffmpeg -loglevel error -y -i "$work/s.y4m" "$work/s.mp4" &&
        [ "$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,r_frame_rate \
             -of csv=p=0 "$work/s.mp4")" = "30/1,3" ] && ok "ffmpeg makes a 3-frame 30 fps video of it" ||
        bad "ffmpeg on the y4m stream"
else
    skipped "ffmpeg is not installed: the video step is not run"
fi
report_end
