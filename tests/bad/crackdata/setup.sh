# crackdata writes the bundled data into an existing folder; its bad inputs
# are its command line and its output folder.
set -e
mkdir out
echo "not a folder" > file.txt
