# All dependencies come from Debian packages (cmake/install_deps.sh).
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FCL REQUIRED IMPORTED_TARGET fcl)
# OpenCV and PCL io link OpenGL/VTK transitively, so only render/ and hardware/ use them.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
# PCL: only the components that do not link VTK (libpcl_io does).
find_package(PCL 1.12 REQUIRED COMPONENTS common features filters segmentation search kdtree sample_consensus octree)
