"""Python client of Meniscus, the digital twin for wet granular rheology.

Talks to ``meniscusd`` over its bus (ZeroMQ + protobuf, the messages of proto/meniscus/v1)::

    import meniscus

    client = meniscus.Client(api="tcp://127.0.0.1:5570")
    job = client.submit("examples/scenes/wet-quick.json")
    for progress in job.watch():
        print(progress["strain"], progress["mu_eff"])
    print(job.result()["mu_eff"])      # the summary, as `meniscus result --json`
    frame = job.series()               # the time series, as `meniscus result --csv`

    with client.open_run("python", "cell.json", "sample.json") as run:
        run.append(samples, block="interval 1")  # stored exactly once, through daemon restarts
"""

from .client import Client
from .errors import BusError, InputError, MeniscusError, RequestError
from .job import Job
from .run import SAMPLE_CHANNELS, Run

__version__ = "0.1.0"
__all__ = ["BusError", "Client", "InputError", "Job", "MeniscusError", "RequestError", "Run",
           "SAMPLE_CHANNELS"]
