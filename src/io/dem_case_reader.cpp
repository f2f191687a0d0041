// DEM case reader (issue 4)
