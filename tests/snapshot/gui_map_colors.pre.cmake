# The white/green map of gui_camera_map_only (made from the fixture run's colors.json), and
# its two counts written into the script: the Colors table must show these, not the run's.
include("${script_dir}/gui_camera_map_only.pre.cmake")
file(READ "${OUTDIR}/${NAME}.json" json)
string(JSON white_n GET "${json}" colors 0 count)
string(JSON green_n GET "${json}" colors 1 count)
file(READ "${script}" text)
string(REPLACE "%WHITE_N%" "${white_n}" text "${text}")
string(REPLACE "%GREEN_N%" "${green_n}" text "${text}")
file(WRITE "${script}" "${text}")
