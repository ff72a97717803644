# A wmrsim sweep as a Kubernetes Indexed Job: pod i runs shard i of 4 (wmrsim reads
# JOB_COMPLETION_INDEX, which Kubernetes sets in Indexed mode, and the shard count
# from WMRSIM_SHARD_COUNT, which must equal `completions`). Every pod writes into one
# ReadWriteMany volume; once the Job completes, the merge Job writes results.csv:
#   kubectl apply -f sweep-indexed-job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/wmrsim-sweep
#   kubectl apply -f merge-job.yaml
# A pod that is evicted and restarted resumes its shard (finished runs are kept).
# Replace the image by one holding the wmrsim binary and the scenarios (the example
# assumes /opt/wmrsim), and the claim by a shared volume of your cluster.
apiVersion: batch/v1
kind: Job
metadata:
  name: wmrsim-sweep
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimitPerIndex: 2  # Kubernetes >= 1.29; drop it on older clusters
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sweep
          image: registry.example.org/wmrsim:latest
          # Exit 3 (some runs diverged) is a finished shard: their rows are results.
          command: ["/bin/sh", "-c",
                    "/opt/wmrsim/bin/wmrsim sweep /opt/wmrsim/scenarios/sweeps/slip_onset.yaml --out /results/slip_onset --jobs 2; s=$?; [ $s -eq 3 ] && exit 0; exit $s"]
          env:
            - name: WMRSIM_SHARD_COUNT
              value: "4"  # = spec.completions
          resources:
            requests: {cpu: "2", memory: 512Mi}
            limits: {cpu: "2", memory: 1Gi}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: wmrsim-results}
