# coopt plot, end to end (cmake -P): every problem is solved with --plot, and its figures,
# animation and report exist and are images of a sensible size; the report renders in
# headless Chromium; a missing or malformed solution.json is exit status 2.
include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# Width and height of a PNG (IHDR, bytes 16-23) or GIF (bytes 6-9, little-endian).
function(image_size path out_w out_h)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "missing ${path}")
  endif()
  file(READ ${path} head LIMIT 24 HEX)
  string(SUBSTRING "${head}" 0 16 magic)
  if(magic STREQUAL "89504e470d0a1a0a")
    string(SUBSTRING "${head}" 32 8 w)
    string(SUBSTRING "${head}" 40 8 h)
    math(EXPR w "0x${w}")
    math(EXPR h "0x${h}")
  elseif(magic MATCHES "^474946383961")  # GIF89a
    string(SUBSTRING "${head}" 12 2 w0)
    string(SUBSTRING "${head}" 14 2 w1)
    string(SUBSTRING "${head}" 16 2 h0)
    string(SUBSTRING "${head}" 18 2 h1)
    math(EXPR w "0x${w1}${w0}")
    math(EXPR h "0x${h1}${h0}")
  else()
    message(FATAL_ERROR "${path} is neither PNG nor GIF (starts ${head})")
  endif()
  set(${out_w} ${w} PARENT_SCOPE)
  set(${out_h} ${h} PARENT_SCOPE)
endfunction()

function(expect_image path min_w min_h)
  image_size(${path} w h)
  if(w LESS min_w OR h LESS min_h OR w GREATER 6000 OR h GREATER 6000)
    message(FATAL_ERROR "${path} is ${w} x ${h}, expected at least ${min_w} x ${min_h}")
  endif()
endfunction()

set(figures states inputs normalised params resimulation residual mesh filmstrip path)
run(0 ${COOPT} list --plugin ${PLUGIN})
string(REGEX MATCHALL "(^|\n)[a-z_]+  \\(" listed "${out}")
foreach(entry IN LISTS listed)
  string(REGEX REPLACE "[\n (]" "" name "${entry}")
  run(0 ${COOPT} solve ${name} --plugin ${PLUGIN} --out ${WORK}/${name} --plot)
  foreach(figure IN LISTS figures)
    expect_image(${WORK}/${name}/${figure}.png 600 200)
    if(NOT EXISTS ${WORK}/${name}/${figure}.svg)
      message(FATAL_ERROR "missing ${WORK}/${name}/${figure}.svg")
    endif()
  endforeach()
  expect_image(${WORK}/${name}/animation.gif 300 200)
  file(READ ${WORK}/${name}/report.html report)
  expect_in("${report}" "${name}")
  expect_in("${report}" "data:image/png;base64,")
  expect_in("${report}" "alt='mesh.png'")
endforeach()

# A refined, non-uniform mesh (the passes in solution.json's refinement) draws its mesh figure.
run(0 ${COOPT} solve cart_pole --refine 1e-6 --out ${WORK}/refined --plot)
expect_image(${WORK}/refined/mesh.png 600 200)
file(READ ${WORK}/refined/solution.json solution)
expect_in("${solution}" "\"refinement\"")
expect_in("${solution}" "\"mesh\"")

# coopt plot on a saved result remakes the same set of files from solution.json alone.
file(REMOVE ${WORK}/bat_perch/filmstrip.png ${WORK}/bat_perch/report.html)
run(0 ${COOPT} plot ${WORK}/bat_perch)
expect_image(${WORK}/bat_perch/filmstrip.png 600 200)
expect_in("${out}" "report.html")

# The bat's report, rendered by a browser from the file.
run(0 ${CHROMIUM} --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1200,1600
    --screenshot=${WORK}/report_screenshot.png file://${WORK}/bat_perch/report.html)
expect_image(${WORK}/report_screenshot.png 1200 1600)
file(SIZE ${WORK}/report_screenshot.png shot_bytes)
if(shot_bytes LESS 50000)  # a blank page compresses to a few kB
  message(FATAL_ERROR "the report's screenshot is ${shot_bytes} bytes: is the page empty?")
endif()

# Bad input: no solution.json, or one that is not JSON, is exit status 2 and names it.
file(MAKE_DIRECTORY ${WORK}/empty)
run(2 ${COOPT} plot ${WORK}/empty)
expect_in("${err}" "solution.json")
file(MAKE_DIRECTORY ${WORK}/broken)
file(WRITE ${WORK}/broken/solution.json "{ not json")
run(2 ${COOPT} plot ${WORK}/broken)
expect_in("${err}" "solution.json")
