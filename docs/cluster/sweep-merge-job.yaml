# Merges the shards of docs/cluster/sweep-job.yaml once that Job is complete:
# writes /results/q2_collision-sweep/sweep.csv and sweep.svg, or fails
# naming the missing, duplicated, foreign or unfinished shards.
apiVersion: batch/v1
kind: Job
metadata:
  name: benchdragon-sweep-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: benchdragon:latest
          command: [benchdragon, sweep-merge, /results/q2_collision-sweep]
          volumeMounts:
            - name: results
              mountPath: /results
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: benchdragon-results
