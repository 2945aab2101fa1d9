# cmake -DFOLDERS=dir,dir,... -P fresh_corpus.cmake: empties each folder (making it if missing).
# The short runs' fixture: each run starts from the committed seeds alone, so that it takes the
# same few seconds however often the suite ran before.
string(REPLACE "," ";" FOLDERS "${FOLDERS}")
foreach(folder ${FOLDERS})
  file(REMOVE_RECURSE ${folder})
  file(MAKE_DIRECTORY ${folder})
endforeach()
