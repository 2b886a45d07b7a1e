# Voluntary disruptions (node drains, upgrades) keep at least one replica serving.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: compass-gait
  labels:
    app.kubernetes.io/name: compass-gait
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: compass-gait
