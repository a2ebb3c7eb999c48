mkdir -p job
N=$(head -c 1048576 /dev/zero | tr '\0' a)
printf 'job: big\nworkers:\n  - {name: r1, kind: robot}\ntasks:\n  - {name: %s, duration: {r1: 1}}\ngroups:\n  - [%s]\n' "$N" "$N" > job/job.yaml
