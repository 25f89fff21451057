# Usage errors exit 2 with one clear line; a missing output directory exits 4;
# nothing is written in any of these cases.
crackdata; echo "exit $?"
crackdata textures; echo "exit $?"
crackdata textures . --only nosuch.png; echo "exit $?"
crackdata textures no/such/dir; echo "exit $?"
crackdata list; echo "exit $?"
ls -A | grep -vx -e .stdout -e .stderr
