# cmake -DIN=<file> -DOUT=<file> -P wrap_raw_string.cmake
# Writes IN's text as one C++ raw string literal, for an #include inside an initializer
# (the shader registry embeds each shader's reflection JSON this way).
file(READ "${IN}" content)
if(content MATCHES "\\)nimbus_raw\"")
  message(FATAL_ERROR "${IN} contains the raw-string delimiter")
endif()
file(WRITE "${OUT}" "R\"nimbus_raw(${content})nimbus_raw\"\n")
