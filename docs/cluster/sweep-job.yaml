# One shard of a benchdragon sweep per pod of a Kubernetes Indexed Job;
# see docs/cluster.md. The pods are numbered 0..N-1 (JOB_COMPLETION_INDEX),
# and `--shard env/N` takes shard K = index + 1. `completions` and the N of
# `env/N` must be equal.
#
#   kubectl apply -f docs/cluster/sweep-job.yaml
#   kubectl wait --for=condition=complete --timeout=2h job/benchdragon-sweep
#   kubectl apply -f docs/cluster/sweep-merge-job.yaml   # or run sweep-merge on the volume
#
# A pod that fails is retried (backoffLimitPerIndex) and resumes its shard
# from the points already on the volume.
apiVersion: batch/v1
kind: Job
metadata:
  name: benchdragon-sweep
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimitPerIndex: 3
  maxFailedIndexes: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sweep
          # An image with the benchdragon binary and the scenes in /scenes.
          image: benchdragon:latest
          command:
            - benchdragon
            - sweep
            - /scenes/q2_collision.ron
            - --set
            - path.pitch=0.40:0.60:0.001
            - --out
            - /results
            - --shard
            - env/8
            - --resume
            - --quiet
          env:
            - name: RAYON_NUM_THREADS
              value: "2"
          resources:
            requests:
              cpu: "2"
              memory: 256Mi
            limits:
              cpu: "2"
              memory: 512Mi
          volumeMounts:
            - name: results
              mountPath: /results
      volumes:
        - name: results
          persistentVolumeClaim:
            # ReadWriteMany: every pod writes its own shard file into one folder.
            claimName: benchdragon-results
