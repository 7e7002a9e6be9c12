telltale_add_gtest(test_io
  SOURCES atomic_file_test.cpp writers_test.cpp cad_export_test.cpp cad_names_test.cpp json_reader_test.cpp project_test.cpp option_table_test.cpp strict_input_test.cpp body_output_test.cpp hull_offsets_project_test.cpp
          step_text_test.cpp output_folder_test.cpp
  LIBS telltale::io
  LABELS solver)
telltale_add_gtest(test_sailcut_import
  SOURCES sailcut_import_test.cpp
  LIBS telltale::io
  LABELS solver)
telltale_internal_headers(test_io io)
