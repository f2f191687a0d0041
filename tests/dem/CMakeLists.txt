# DEM test suite (issue 4): one file per source unit.
rockshed_add_test_suite(test_dem
  SOURCES test_contact_law.cpp test_disc_geometry.cpp test_body.cpp test_cell_list.cpp
          test_world.cpp test_packing.cpp
  LIBS rockshed::dem)
