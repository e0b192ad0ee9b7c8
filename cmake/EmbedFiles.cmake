# laserslam_embed_files(TARGET HEADER <path under generated/> ENTRIES <name> <file> ...)
# Generates a header with one `inline constexpr std::string_view <name>` per file, holding the
# file's text (the report page's script and styles), rebuilt whenever a file changes, so the
# front end's sources live in the repository as plain files and the binary needs none at run time.
function(laserslam_embed_files target)
  cmake_parse_arguments(ARG "" "HEADER" "ENTRIES" ${ARGN})
  set(output "${PROJECT_BINARY_DIR}/generated/${ARG_HEADER}")
  set(files)
  set(index 0)
  list(LENGTH ARG_ENTRIES count)
  while(index LESS count)
    math(EXPR next "${index} + 1")
    list(GET ARG_ENTRIES ${next} file)
    list(APPEND files "${CMAKE_CURRENT_SOURCE_DIR}/${file}")
    math(EXPR index "${index} + 2")
  endwhile()
  string(REPLACE ";" "|" entries "${ARG_ENTRIES}")
  add_custom_command(
    OUTPUT "${output}"
    COMMAND "${CMAKE_COMMAND}" "-DOUTPUT=${output}" "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
            "-DENTRIES=${entries}" -P "${PROJECT_SOURCE_DIR}/cmake/EmbedFilesScript.cmake"
    DEPENDS ${files} "${PROJECT_SOURCE_DIR}/cmake/EmbedFilesScript.cmake"
    COMMENT "Embedding ${ARG_HEADER}"
    VERBATIM)
  target_sources(${target} PRIVATE "${output}")
  target_include_directories(${target} PRIVATE "${PROJECT_BINARY_DIR}/generated")
endfunction()
