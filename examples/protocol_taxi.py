"""Does learning lower the entropy of behaviour on Taxi? Run:
python examples/protocol_taxi.py --seeds 10"""

from protocol_tabular import main

if __name__ == "__main__":
    main("Taxi-v4", episodes=1500, every=5000, alpha=0.5, gamma=0.99, eps=0.1)
