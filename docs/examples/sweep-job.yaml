# A vecsra sweep as a Kubernetes Indexed Job (docs/sweeps.md): pod K flies shard K of 8
# (JOB_COMPLETION_INDEX), writing /out/shard-K.jsonl on a shared volume; then
# docs/examples/sweep-merge-job.yaml joins them. The image is any image with vecsra-cli on
# PATH (e.g. built from the release binary); the claim `vecsra-sweep` any ReadWriteMany volume.
#   kubectl apply -f docs/examples/sweep-job.yaml
#   kubectl wait --for=condition=complete job/vecsra-sweep --timeout=24h
#   kubectl apply -f docs/examples/sweep-merge-job.yaml
apiVersion: batch/v1
kind: Job
metadata:
  name: vecsra-sweep
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sweep
          image: vecsra:latest
          resources:
            requests:
              cpu: "2"
          env:
            - name: SCENARIO
              value: delivery
            - name: SEEDS
              value: "1..10000"
            - name: SHARDS
              value: "8"
            - name: JOBS
              value: "2"
            - name: SWEEP_DIR
              value: /out
          command: ["/bin/sh", "-c"]
          args:
            - |
              set -eu
              status=0
              vecsra-cli sweep --scenario "$SCENARIO" --seeds "$SEEDS" \
                  --shard "$JOB_COMPLETION_INDEX/$SHARDS" --jobs "$JOBS" \
                  --out "$SWEEP_DIR/shard-$JOB_COMPLETION_INDEX.jsonl" || status=$?
              # 1: some mission failed (a result, in the lines); 2: bad input.
              [ "$status" -le 1 ]
          volumeMounts:
            - name: out
              mountPath: /out
      volumes:
        - name: out
          persistentVolumeClaim:
            claimName: vecsra-sweep
