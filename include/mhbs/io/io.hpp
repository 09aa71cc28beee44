// Umbrella of the output layer: CSV, JSON, packing files, SVG/PNG pictures and charts, VTK.
#pragma once

#include "mhbs/io/chart.hpp"
#include "mhbs/io/csv_log.hpp"
#include "mhbs/io/json_object.hpp"
#include "mhbs/io/packing_file.hpp"
#include "mhbs/io/png.hpp"
#include "mhbs/io/specimen_picture.hpp"
#include "mhbs/io/svg_canvas.hpp"
#include "mhbs/io/vtk.hpp"
