apiVersion: v1
kind: Service
metadata:
  name: compass-gait
  labels:
    app.kubernetes.io/name: compass-gait
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: compass-gait
  ports:
    - name: http
      port: 80
      targetPort: http
      protocol: TCP
