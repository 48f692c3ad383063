# Every dependency comes from a Debian 12 package (scripts/setup.sh installs them).
find_package(PkgConfig REQUIRED)

# Bullet in double precision: contacts and integration are as exact as the solver allows.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The knowledge tier's RDF files: Serd for Turtle and N-Triples, Raptor2 for RDF/XML; Rasqal
# parses SPARQL.
pkg_check_modules(SERD REQUIRED IMPORTED_TARGET serd-0)
pkg_check_modules(RAPTOR2 REQUIRED IMPORTED_TARGET raptor2)
pkg_check_modules(RASQAL REQUIRED IMPORTED_TARGET rasqal)
# The XML catalogs beside ontologies (kb/ontology_catalog.cc): libxml2, Raptor's own XML parser.
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
# The SWRL string built-ins (kb/internal/string_builtins.cc): ICU for Unicode case and regexes.
pkg_check_modules(ICU REQUIRED IMPORTED_TARGET icu-uc icu-i18n)
# A campaign's results database (diagnosis/results_database.cc).
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
# Plots (renders/plot.cc): PLplot, whose PNG and SVG devices come from plplot-driver-cairo;
# Renders (renders/offscreen_renderer.cc): OpenGL on OSMesa, Mesa's software rasteriser.
# libpng writes the renders and reads PNG files back in the tests.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
# SHA-256 and MD5 (base/digest.cc): OpenSSL's libcrypto.
pkg_check_modules(LIBCRYPTO REQUIRED IMPORTED_TARGET libcrypto)
# ROS 1 bags (robots/telemetry_bag.cc): Debian's rosbag_storage writes and reads format 2.0, the
# message packages' generated headers give the standard types (robots/ros1_types.h). Debian's
# rosbag/bag.h includes ROS 2-era pluginlib headers from folders of their own, and the
# rosbag_storage.pc names a pluginlib.pc that does not exist: the library is found by name.
pkg_check_modules(ROSCPP_SERIALIZATION REQUIRED IMPORTED_TARGET roscpp_serialization rostime)
find_library(ROSBAG_STORAGE_LIBRARY rosbag_storage REQUIRED)
find_library(CONSOLE_BRIDGE_LIBRARY console_bridge REQUIRED)
find_package(Boost REQUIRED COMPONENTS filesystem)
set(faultbench_rosbag_includes)
foreach(dir pluginlib class_loader rcpputils rcutils ament_index_cpp)
  find_path(faultbench_${dir}_include NAMES ${dir} PATHS /usr/include REQUIRED NO_DEFAULT_PATH)
  list(APPEND faultbench_rosbag_includes /usr/include/${dir})
endforeach()
find_path(faultbench_rosbag_header rosbag/bag.h REQUIRED)
add_library(faultbench_rosbag INTERFACE)
target_include_directories(faultbench_rosbag SYSTEM INTERFACE ${faultbench_rosbag_includes})
target_link_libraries(faultbench_rosbag INTERFACE ${ROSBAG_STORAGE_LIBRARY}
                      ${CONSOLE_BRIDGE_LIBRARY} Boost::filesystem PkgConfig::ROSCPP_SERIALIZATION)
# Campaigns over MPI ranks (cluster/): Debian's OpenMPI, optional. Without it `faultbench
# campaign` runs on threads of one process, and refuses to start under mpirun.
set(FAULTBENCH_WITH_MPI OFF)
if(FAULTBENCH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(FAULTBENCH_WITH_MPI ON)
  endif()
endif()
message(STATUS "faultbench: campaigns over MPI ranks: ${FAULTBENCH_WITH_MPI}")
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# OMPL's config exports variables, not a target: wrap them, with its headers as system headers.
find_package(ompl REQUIRED)
set(faultbench_ompl_includes ${OMPL_INCLUDE_DIRS})
list(REMOVE_ITEM faultbench_ompl_includes /usr/include)  # -isystem /usr/include breaks #include_next
add_library(faultbench_ompl INTERFACE)
target_include_directories(faultbench_ompl SYSTEM INTERFACE ${faultbench_ompl_includes})
target_link_libraries(faultbench_ompl INTERFACE ${OMPL_LIBRARIES})
