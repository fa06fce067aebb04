"""Each class is declared in the header of the file that implements it (docs/architecture.md,
"Habits"): a member defined in src/X.cpp belongs to a class declared in src/X.h. Run as
python3 one_class_one_header.py <source dir> (the ctest Layout.OneClassOneHeader)."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
declared = {}  # class name -> headers declaring it
for header in (root / "src").rglob("*.h"):
    for name in re.findall(r"^\s*(?:class|struct)\s+(\w+)(?:\s+final)?\s*(?::[^{;]*)?\{",
                           header.read_text(), re.M):
        declared.setdefault(name, set()).add(header.relative_to(root).as_posix())

# Out-of-line member definitions: "Name::member(...) ... {" at the start of a line.
definition = re.compile(r"^[\w:<>,\s\*&]*?\b(\w+)::(?:~?\w+|operator[^(]*)\([^;]*?\)\s*"
                        r"(?:const)?\s*(?:noexcept)?\s*(?::[^{]*)?\{", re.M)
offences = []
for source in sorted((root / "src").rglob("*.cpp")):
    own = source.with_suffix(".h").relative_to(root).as_posix()
    for name in sorted(set(definition.findall(source.read_text()))):
        if name in declared and own not in declared[name]:
            offences.append(f"  {source.relative_to(root)}: defines members of {name}, "
                            f"declared in {', '.join(sorted(declared[name]))}")
if offences:
    print("classes implemented outside the file of their header:\n" + "\n".join(offences))
    sys.exit(1)
print(f"one class, one header: holds ({root})")
