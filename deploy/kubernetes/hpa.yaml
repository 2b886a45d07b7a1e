# Scale on CPU: the work is CPU-bound (the solver), and memory stays flat.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: compass-gait
  labels:
    app.kubernetes.io/name: compass-gait
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: compass-gait
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
