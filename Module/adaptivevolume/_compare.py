"""The error of an RGBA image against a reference, as vtkAdaptiveVolumeImageComparison
measures it, on numpy arrays (h*w, 4), for either variant."""
import numpy as np


def compare(image, reference, tolerance, covered=None):
    """Per channel R, G, B, A over the covered pixels (default: where either image has alpha):
    the fraction whose error exceeds the tolerance, the max and the mean error."""
    image, reference = np.asarray(image, np.float64), np.asarray(reference, np.float64)
    if image.shape != reference.shape or image.ndim != 2 or image.shape[1] != 4:
        raise ValueError("compare needs two (pixels, 4) arrays of the same size")
    if covered is None:
        covered = (image[:, 3] > 0) | (reference[:, 3] > 0)
    error = np.abs(image - reference)[np.asarray(covered, bool)]
    if len(error) == 0:
        zeros = [0.0] * 4
        return {"covered": 0, "above": zeros, "max": zeros, "mean": zeros}
    return {"covered": int(len(error)), "above": list((error > tolerance).mean(axis=0)),
            "max": list(error.max(axis=0)), "mean": list(error.mean(axis=0))}
