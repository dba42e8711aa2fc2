# A Kubernetes Indexed Job that renders frames 0 to 14999 of the Solar
# System at 4K in 64 shards, 16 at a time (doc/farm.md). Each pod runs
# task.sh, which turns JOB_COMPLETION_INDEX (0 to 63) into its --shard; a
# pod that fails is retried and skips the frames already on the volume.
apiVersion: batch/v1
kind: Job
metadata:
  name: render-frame
spec:
  completionMode: Indexed
  completions: 64
  parallelism: 16
  backoffLimitPerIndex: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: render
          image: ffraster:0.2.0          # any image with render-frame and the scene
          resources:
            requests: { cpu: "4" }
          command: ["sh", "/opt/ffraster/scripts/farm/task.sh",
                    "/scene/solar_system.xml", "/out/frame-%05d.png", "0", "14999", "64",
                    "--size", "3840x2160", "--threads", "4"]
          volumeMounts:
            - { name: scene, mountPath: /scene }
            - { name: out, mountPath: /out }
      volumes:
        - name: scene
          configMap: { name: solar-system-scene }
        - name: out
          persistentVolumeClaim: { claimName: render-frames }
