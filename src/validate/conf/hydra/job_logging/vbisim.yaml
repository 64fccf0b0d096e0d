# Logging of python -m validate (selected in config.yaml): plain lines on the console, the
# same lines in <run dir>/app.log (with their time), libraries' INFO chatter kept out.
# The console handler writes to stdout; warnings and the one-line error of bad input go to
# stderr, so a refused input prints exactly one line there (validate/console.py).
version: 1
formatters:
  console:
    (): validate.console.ConsoleFormatter
  file:
    format: '[%(asctime)s] %(message)s'
    datefmt: '%H:%M:%S'
filters:
  below_warning:
    (): validate.console.BelowWarning
handlers:
  console:
    class: logging.StreamHandler
    formatter: console
    stream: ext://sys.stdout
    filters: [below_warning]
  console_err:
    class: logging.StreamHandler
    formatter: console
    stream: ext://sys.stderr
    level: WARNING
  file:
    class: logging.FileHandler
    formatter: file
    filename: ${hydra.runtime.output_dir}/${hydra.job.name}.log
root:
  level: INFO
  handlers: [console, console_err, file]
loggers:
  mlflow:
    level: WARNING
  alembic:
    level: WARNING
  sqlalchemy:
    level: WARNING
  numba:
    level: WARNING
  matplotlib:
    level: WARNING
disable_existing_loggers: false
