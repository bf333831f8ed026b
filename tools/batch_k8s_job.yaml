# A strider batch as a Kubernetes indexed Job: `completions` is the shard
# count, each pod renders shard JOB_COMPLETION_INDEX + 1 into a shared
# volume (docs/shots.md, "Batch"). Build an image with the repository at
# /strider and its build done (tools/strider test builds it), then
#   kubectl apply -f tools/batch_k8s_job.yaml
apiVersion: batch/v1
kind: Job
metadata:
  name: strider-batch
spec:
  completions: 4
  parallelism: 4
  completionMode: Indexed
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: strider
          image: registry.example.com/strider:latest   # your image with /strider built
          workingDir: /strider
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec tools/strider batch scenes/batches/shipped.toml --out /renders/batch
              --shard "$((JOB_COMPLETION_INDEX + 1))/4"
          resources:
            requests: {cpu: "8", memory: 8Gi}
          volumeMounts:
            - {name: renders, mountPath: /renders}
            - {name: shared, mountPath: /shared, readOnly: true}   # ../shared/mocap for nn and replays
      volumes:
        - name: renders
          persistentVolumeClaim: {claimName: strider-renders}   # ReadWriteMany
        - name: shared
          persistentVolumeClaim: {claimName: strider-shared}
