# Merges the shards of sweep-indexed-job.yaml into /results/slip_onset/results.csv,
# byte for byte the table of an unsharded sweep. Apply it once that Job completed.
apiVersion: batch/v1
kind: Job
metadata:
  name: wmrsim-merge
spec:
  backoffLimit: 1
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.org/wmrsim:latest
          command: ["/opt/wmrsim/bin/wmrsim", "merge", "/results/slip_onset"]
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: wmrsim-results}
