"""Loads a swesph profile file in headless QGIS (Debian python3-qgis) as a user would, through the MDAL mesh
provider, and checks what QGIS shows: a valid 1D mesh with one vertex per output node and one edge between
neighbours, the case's CRS, the bed as vertex elevation, and the field variables as dataset groups over time.

Usage: check_qgis.py PROFILE.nc EPSG_CODE NODE_COUNT RECORD_COUNT
"""
import os
import sys

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
from qgis.core import QgsApplication, QgsMesh, QgsMeshLayer  # noqa: E402

path, epsg, nodes, records = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
QgsApplication.setPrefixPath("/usr", True)
app = QgsApplication([], False)
app.initQgis()
layer = QgsMeshLayer(path, "profiles", "mdal")
assert layer.isValid(), f"QGIS could not load {path} as a mesh: {layer.error().summary()}"
provider = layer.dataProvider()
mesh = QgsMesh()
provider.populateMesh(mesh)
assert mesh.vertexCount() == nodes, (mesh.vertexCount(), nodes)
assert mesh.edgeCount() == nodes - 1, mesh.edgeCount()
assert layer.crs().authid() == f"EPSG:{epsg}", layer.crs().authid()
groups = {provider.datasetGroupMetadata(i).name(): i for i in range(provider.datasetGroupCount())}
# MDAL names a group by the variable's long_name; the bed (mesh1d_node_z) is QGIS's "Bed Elevation".
assert "Bed Elevation" in groups, sorted(groups)
for name in ("water depth", "depth-averaged velocity along the channel", "discharge per metre of width"):
    assert name in groups, f"{name} not among QGIS's dataset groups {sorted(groups)}"
    assert provider.datasetCount(groups[name]) == records, (name, provider.datasetCount(groups[name]))
print("ok", sorted(groups))
app.exitQgis()
