"""Function-object output (postProcessing/<name>/<startTime>/<name>.dat: a `#` header of
column names, then one row of numbers per execution) as a dict of numpy arrays by column."""
import numpy as np


def read_dat(path):
    """Columns of a function-object .dat file as a dict of numpy arrays."""
    with open(path) as fh:
        header = None
        rows = []
        for line in fh:
            if line.startswith("#"):
                header = line[1:].split()
            elif line.strip():
                rows.append([float(v) for v in line.split()])
    data = np.array(rows)
    return {name: data[:, i] for i, name in enumerate(header)}
