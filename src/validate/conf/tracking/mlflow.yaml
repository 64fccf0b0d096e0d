# MLflow tracking (docs/architecture.md, File contract; docs/tracking.md).
# uri: null -> embedded SQLite store <project root>/mlruns/mlflow.db, artifacts in mlruns/artifacts;
#      or sqlite:////abs/path/mlflow.db, or a tracking server such as http://127.0.0.1:5000.
# experiment: null -> the case name (case.name), else "vbisim" (single runs and sweeps).
enabled: true
uri: null
experiment: null
