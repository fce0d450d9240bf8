"""Exit 1 unless the PNG has at least MIN distinct colours (a coloured particle plot, not a blank view).
    pvbatch tests/paraview/count_colours.py PICTURE.png MIN
"""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

reader = vtkPNGReader()
reader.SetFileName(sys.argv[1])
reader.Update()
pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
colours = len(np.unique(pixels.reshape(pixels.shape[0], -1), axis=0))
print(f"{sys.argv[1]}: {colours} distinct colours")
sys.exit(0 if colours >= int(sys.argv[2]) else 1)
