# stride::x3d — file formats (filled in by the exporter issue)
