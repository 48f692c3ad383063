# Developer tools that are not part of the bench's libraries.
add_subdirectory(owl_convert)
