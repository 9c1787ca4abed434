# Device drivers: one device class per folder, each an interface + real + fake.
