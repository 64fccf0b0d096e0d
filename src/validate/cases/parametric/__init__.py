"""The parametric study (placeholder of this branch; main has the package)."""
