# Joins the shards written by docs/examples/sweep-job.yaml (docs/sweeps.md): /out/sweep.jsonl
# holds every run in seed order and the summary, /out/summary.json the summary alone.
apiVersion: batch/v1
kind: Job
metadata:
  name: vecsra-sweep-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: vecsra:latest
          env:
            - name: SWEEP_DIR
              value: /out
          command: ["/bin/sh", "-c"]
          args:
            - |
              set -eu
              status=0
              vecsra-cli sweep merge "$SWEEP_DIR"/shard-*.jsonl --out "$SWEEP_DIR/sweep.jsonl" \
                  --json > "$SWEEP_DIR/summary.json" || status=$?
              # 1: some mission failed (failing_seeds); 2: a missing, repeated or bad shard.
              [ "$status" -le 1 ]
          volumeMounts:
            - name: out
              mountPath: /out
      volumes:
        - name: out
          persistentVolumeClaim:
            claimName: vecsra-sweep
