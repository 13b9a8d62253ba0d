# glint on Kubernetes: an Indexed Job renders one tile per pod, a second Job merges them.
# Not run by the test suite; an example to adapt. Steps:
#   1. Build an image with glint on its PATH (e.g. Debian 12 + scripts/install-deps + a build)
#      and push it; replace "registry.example.com/glint:0.1.0" below.
#   2. Put the scene (the .gltf with its .bin and textures) on the shared volume under scenes/,
#      e.g. with `kubectl cp` into a pod that mounts it.
#   3. kubectl apply -f k8s-render-job.yaml
#      kubectl wait --for=condition=complete --timeout=24h job/glint-render
#      kubectl apply -f k8s-merge-job.yaml
# TILES below must equal `completions`: pod I (JOB_COMPLETION_INDEX) renders --tile I/TILES.
# Every pod gets the same flags and image, or glint merge refuses the parts.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: glint-shared
spec:
  accessModes: [ReadWriteMany]  # Written by every render pod at once: needs e.g. NFS or CephFS.
  resources:
    requests:
      storage: 10Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: glint-render
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimitPerIndex: 2  # Kubernetes 1.29+; drop it on older clusters (backoffLimit applies).
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: render
          image: registry.example.com/glint:0.1.0
          env:
            - name: TILES
              value: "8"
            - name: SCENE
              value: /shared/scenes/scene.gltf
          command: ["/bin/sh", "-c"]
          args:
            - >-
              mkdir -p /shared/parts &&
              exec glint render "$SCENE" -o "/shared/parts/part_${JOB_COMPLETION_INDEX}.exr"
              --tile "${JOB_COMPLETION_INDEX}/${TILES}" --threads 4 -q
              --res 1920x1080 --spp 256 --integrator path --seed 0
          resources:
            requests:
              cpu: "4"
              memory: 2Gi
          volumeMounts:
            - name: shared
              mountPath: /shared
      volumes:
        - name: shared
          persistentVolumeClaim:
            claimName: glint-shared
