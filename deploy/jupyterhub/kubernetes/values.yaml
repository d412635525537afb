# Zero to JupyterHub (the "jupyterhub" Helm chart, 4.x) for vdlab: more than one machine.
# deploy/jupyterhub/README.md ("Many machines: Kubernetes") says how to build the image and
# install the chart:
#   helm upgrade --install vdlab jupyterhub/jupyterhub --namespace vdlab --create-namespace \
#        --values deploy/jupyterhub/kubernetes/values.yaml
# Not installed here (no Kubernetes, no Docker on the machine this was written on): the
# tests check that it parses and holds what the chart and the course need.

hub:
  config:
    JupyterHub:
      # Students come from the course's LMS (LTI 1.3); see jupyterhub_config.py for OAuth.
      authenticator_class: ltiauthenticator.lti13.auth.LTI13Authenticator
    LTI13Authenticator:
      issuer: https://lms.example.edu
      authorize_url: https://lms.example.edu/mod/lti/auth.php
      jwks_endpoint: https://lms.example.edu/mod/lti/certs.php
      client_id: ["change-me"]
      username_key: sub
    Authenticator:
      allow_all: true
      admin_users: []

singleuser:
  # The image binder/ defines, built with repo2docker (README.md): vdlab, nbgitpuller,
  # nbgrader, and binder/start putting jupyter-config/ on JUPYTER_CONFIG_PATH.
  image:
    name: registry.example.edu/vdlab/singleuser
    tag: "change-me"
  defaultUrl: /lab
  # Requests from benchmarks/hub_load.py (deploy/jupyterhub/README.md, "How many students
  # a machine holds"): a student after Session 1 with its explorer open uses 0.27-0.31 GiB
  # (server and kernel); the guarantee leaves room for a second notebook's kernel, the
  # limit for all three sessions' kernels at once.
  memory:
    guarantee: 512M
    limit: 1536M
  # A dragged explorer's kernel used 0.10-0.11 of a core at 30 frames/s (the server's relay
  # comes on top), a student reading or typing almost none: 0.1 packs about 60 students on
  # an 8-core node; the limit lets one student's solve use a whole core.
  cpu:
    guarantee: 0.1
    limit: 1.0
  startTimeout: 300
  storage:
    type: dynamic
    capacity: 1Gi
    # nbgrader's exchange: one ReadWriteMany volume (NFS, CephFS ...) shared by every pod
    extraVolumes:
      - name: nbgrader-exchange
        persistentVolumeClaim:
          claimName: nbgrader-exchange
    extraVolumeMounts:
      - name: nbgrader-exchange
        mountPath: /srv/nbgrader/exchange
  extraEnv:
    VDLAB_NBGRADER_EXCHANGE: /srv/nbgrader/exchange
    VDLAB_COURSE_ID: vdlab

# Stop servers idle for an hour (their files stay on their volumes); an explorer being
# dragged counts as activity.
cull:
  enabled: true
  timeout: 3600
  every: 600

# 300 students arriving at 9:00: keep nodes warm and pack them.
scheduling:
  userScheduler:
    enabled: true
  podPriority:
    enabled: true
  userPlaceholder:
    enabled: true
    replicas: 20

prePuller:
  hook:
    enabled: true
  continuous:
    enabled: true
