# The merge step for k8s-render-job.yaml: apply it once job/glint-render is complete
# (kubectl wait --for=condition=complete job/glint-render). glint merge refuses missing,
# overlapping or mismatched parts with a message in the pod's log (kubectl logs job/glint-merge).
apiVersion: batch/v1
kind: Job
metadata:
  name: glint-merge
spec:
  backoffLimit: 0  # A refused merge will not succeed on a retry.
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.com/glint:0.1.0
          command: ["/bin/sh", "-c"]
          args:
            - exec glint merge /shared/parts/part_*.exr -o /shared/frame.exr
          volumeMounts:
            - name: shared
              mountPath: /shared
      volumes:
        - name: shared
          persistentVolumeClaim:
            claimName: glint-shared
