# An experiment as a Kubernetes Indexed Job: pod i plays shard i of N
# (`hamr-manager run-shard`) with the image of docker/Dockerfile and writes
# its bundle to /bundles/shard-<i>-of-<N> on a shared volume; then import
# the bundles into a manager (`hamrctl experiment import`, docs/cluster.md).
#
#   kubectl apply -f docker/k8s/experiment-job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/hamr-experiment
#
# Before applying: push the image where the cluster pulls from and name it
# in `image`, put your plan in the ConfigMap, and keep SHARDS equal to
# `completions`. The volume must be shared by every pod (ReadWriteMany:
# NFS, CephFS, a cloud file store); pick its storageClassName.
apiVersion: v1
kind: ConfigMap
metadata:
  name: hamr-experiment-plan
data:
  # The plan (docs/experiments.md): a POST /experiments body (a ready-made
  # plan by name with overrides) or a whole plan document; it must name its
  # seed, which every shard shares.
  plan.json: |
    {"plan": "aa", "games": 40, "half_time": 300, "seed": 7}
---
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: hamr-experiment-bundles
spec:
  accessModes: [ReadWriteMany]
  resources:
    requests:
      storage: 5Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: hamr-experiment
  labels:
    app.kubernetes.io/name: hamr
    app.kubernetes.io/component: experiment-shard
spec:
  completionMode: Indexed
  completions: 4      # N shards; SHARDS below says the same
  parallelism: 4      # shards played at once
  # Each shard is retried on its own, twice at most, and a failed one does
  # not stop the others (Kubernetes 1.29 and later; on older clusters drop
  # these two fields and podFailurePolicy, and set backoffLimit).
  backoffLimitPerIndex: 2
  podFailurePolicy:
    rules:
      # run-shard's 1 (a game failed; the bundle is written and importable)
      # and 2 (a bad plan or option, or a finished bundle already there):
      # playing the shard again cannot do better.
      - action: FailIndex
        onExitCodes:
          containerName: shard
          operator: In
          values: [1, 2]
  template:
    metadata:
      labels:
        app.kubernetes.io/name: hamr
        app.kubernetes.io/component: experiment-shard
    spec:
      restartPolicy: Never
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001    # the image's hamr user
        runAsGroup: 10001
        fsGroup: 10001      # so the user may write the bundle volume
      initContainers:
        # A pod that died mid-shard (evicted, out of memory) left a bundle
        # without its manifest, which run-shard refuses to write over: the
        # retry starts from an empty folder (docs/bundles.md).
        - name: clear-unfinished-bundle
          image: hamr:latest
          imagePullPolicy: IfNotPresent
          command:
            - sh
            - -c
            - test -e "$BUNDLE/manifest.json" || rm -rf "$BUNDLE"
          env:
            - name: SHARDS
              value: "4"
            - name: JOB_COMPLETION_INDEX
              valueFrom:
                fieldRef:
                  fieldPath: metadata.annotations['batch.kubernetes.io/job-completion-index']
            - name: BUNDLE
              value: /bundles/shard-$(JOB_COMPLETION_INDEX)-of-$(SHARDS)
          volumeMounts:
            - name: bundles
              mountPath: /bundles
      containers:
        - name: shard
          image: hamr:latest
          imagePullPolicy: IfNotPresent
          # The image's entrypoint is hamr-manager (under tini).
          args:
            - run-shard
            - --plan
            - /plan/plan.json
            - --shard
            - $(JOB_COMPLETION_INDEX)
            - --of
            - $(SHARDS)
            - --out
            - /bundles/shard-$(JOB_COMPLETION_INDEX)-of-$(SHARDS)
          env:
            - name: SHARDS
              value: "4"
            # The Job controller sets this itself on Kubernetes 1.22 and
            # later; spelled out so $(JOB_COMPLETION_INDEX) above expands on
            # any version with Indexed Jobs.
            - name: JOB_COMPLETION_INDEX
              valueFrom:
                fieldRef:
                  fieldPath: metadata.annotations['batch.kubernetes.io/job-completion-index']
          resources:
            requests:
              cpu: "2"        # one game keeps about 1.7 cores busy
              memory: 1Gi
          volumeMounts:
            - name: plan
              mountPath: /plan
              readOnly: true
            - name: bundles
              mountPath: /bundles
      volumes:
        - name: plan
          configMap:
            name: hamr-experiment-plan
        - name: bundles
          persistentVolumeClaim:
            claimName: hamr-experiment-bundles
