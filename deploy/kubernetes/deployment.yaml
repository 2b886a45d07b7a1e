# compass-gait: a stateless HTTP service, so it scales out as identical replicas behind the
# Service. Set the image to where you pushed `docker build -t compass-gait .`.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: compass-gait
  labels:
    app.kubernetes.io/name: compass-gait
spec:
  # The HorizontalPodAutoscaler owns the count from here on (2 to 10).
  replicas: 2
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: compass-gait
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 1
      maxUnavailable: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: compass-gait
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "8080"
        prometheus.io/path: /metrics
    spec:
      automountServiceAccountToken: false
      # SIGTERM: the preStop pause lets the endpoints controller take the pod out of the
      # Service first; then the server refuses new connections and finishes the requests in
      # flight within COMPASS_GAIT_SHUTDOWN_GRACE_MS (20 s), well inside these 30 s.
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 65532
        runAsGroup: 65532
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: compass-gait
      containers:
        - name: compass-gait
          image: compass-gait:0.1.0
          imagePullPolicy: IfNotPresent
          args: ["serve"]
          ports:
            - name: http
              containerPort: 8080
              protocol: TCP
          env:
            - name: COMPASS_GAIT_ADDR
              value: "0.0.0.0:8080"
            - name: COMPASS_GAIT_LOG_FORMAT
              value: json
            - name: COMPASS_GAIT_LOG
              value: info
            # One heavy request per CPU of the limit below; the rest are shed with 503.
            - name: COMPASS_GAIT_HEAVY_CONCURRENCY
              value: "2"
            - name: COMPASS_GAIT_REQUEST_TIMEOUT_MS
              value: "10000"
            - name: COMPASS_GAIT_SHUTDOWN_GRACE_MS
              value: "20000"
          resources:
            requests:
              cpu: 500m
              memory: 64Mi
            limits:
              cpu: "2"
              memory: 256Mi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            runAsNonRoot: true
            capabilities:
              drop: ["ALL"]
          startupProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 1
            failureThreshold: 30
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 10
            timeoutSeconds: 2
            failureThreshold: 3
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 1
          lifecycle:
            preStop:
              # No shell in the image (distroless): the kubelet's own sleep action.
              sleep:
                seconds: 5
